// Conversions between the language library's types and ttr.v1 protos (the
// only file of the service that knows both). Pure functions; thread-safe.
#ifndef TTR_SERVICES_LANGUAGE_PROTO_CONVERT_H_
#define TTR_SERVICES_LANGUAGE_PROTO_CONVERT_H_

#include <string>

#include "services/language/analyzer.h"
#include "ttr/v1/common.pb.h"

namespace language {

// "bringing" -> TASK_TYPE_BRINGING; unknown -> TASK_TYPE_UNSPECIFIED.
ttr::v1::TaskType TaskTypeToProto(const std::string& task);
// "object" -> ROLE_OBJECT; unknown -> ROLE_UNSPECIFIED.
ttr::v1::Role RoleToProto(const std::string& role);
void ToProto(const ParsedInstruction& parsed, ttr::v1::Task* out);

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_PROTO_CONVERT_H_
