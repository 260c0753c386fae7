// base.h plus the generated ttr.v1 messages and stubs: the precompiled header of the
// project's libraries, binaries, benchmarks and fuzz targets.
#include "base.h"

#include "ttr/v1/captioning.grpc.pb.h"
#include "ttr/v1/common.pb.h"
#include "ttr/v1/dialogue.grpc.pb.h"
#include "ttr/v1/grounding.grpc.pb.h"
#include "ttr/v1/language.grpc.pb.h"
#include "ttr/v1/session.grpc.pb.h"
