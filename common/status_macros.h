// Early-return helpers for absl::Status / absl::StatusOr (abseil 20220623 has no
// ABSL_RETURN_IF_ERROR). Usage:
//   TTR_RETURN_IF_ERROR(Validate(request));
//   TTR_ASSIGN_OR_RETURN(Parsed parsed, Parse(text));
#ifndef TTR_COMMON_STATUS_MACROS_H_
#define TTR_COMMON_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define TTR_RETURN_IF_ERROR(expr)                \
  do {                                           \
    const ::absl::Status ttr_status_ = (expr);   \
    if (!ttr_status_.ok()) return ttr_status_;   \
  } while (0)

#define TTR_STATUS_CONCAT_INNER_(a, b) a##b
#define TTR_STATUS_CONCAT_(a, b) TTR_STATUS_CONCAT_INNER_(a, b)

#define TTR_ASSIGN_OR_RETURN(lhs, expr) \
  TTR_ASSIGN_OR_RETURN_IMPL_(TTR_STATUS_CONCAT_(ttr_statusor_, __LINE__), lhs, expr)

#define TTR_ASSIGN_OR_RETURN_IMPL_(statusor, lhs, expr) \
  auto statusor = (expr);                               \
  if (!statusor.ok()) return statusor.status();         \
  lhs = std::move(statusor).value()

#endif  // TTR_COMMON_STATUS_MACROS_H_
