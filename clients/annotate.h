// Draws what the robot saw and what the back end made of it, for an operator:
// the scene (the decoded image, or a white canvas of the image size when the scene
// is regions only), every input region as a thin grey box, every candidate as a
// coloured box labelled "#i caption (score)", and the chosen object (the plan's
// grounded candidate) as a thick green box labelled "CHOSEN". A header band shows
// the ambiguity state and what the robot says. Thread-safe (no shared state).
#ifndef TTR_CLIENTS_ANNOTATE_H_
#define TTR_CLIENTS_ANNOTATE_H_

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "absl/status/statusor.h"
#include "ttr/v1/session.pb.h"

namespace clients {

// The grounded object of a plan (the first action argument bound to a candidate).
std::optional<ttr::v1::Candidate> ChosenObject(const ttr::v1::ResolveResponse& response);

// The annotated picture. INVALID_ARGUMENT when the scene image cannot be decoded.
absl::StatusOr<cv::Mat> RenderAnnotation(const ttr::v1::Scene& scene,
                                         const ttr::v1::ResolveResponse& response);

// RenderAnnotation written to `path` (format by extension, e.g. .png).
absl::Status WriteAnnotation(const ttr::v1::Scene& scene, const ttr::v1::ResolveResponse& response,
                             const std::string& path);

}  // namespace clients

#endif  // TTR_CLIENTS_ANNOTATE_H_
