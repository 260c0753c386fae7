// Flags shared by every ttr-client command.
#include <string>

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, address, "127.0.0.1:50051", "Server HOST:PORT. Env: TTR_ADDRESS");
