// Carries out one turn of a robot's conversation on the Turn it is given:
// Instruct (parse, plan, look), Observe (caption, annotate, ground), Answer
// (interpret, then the step conversation.h decides) and Cancel, calling the
// language, grounding and dialogue services. It changes only the turn; storing
// it is the resolver's job (resolver.h). Blocking; thread-safe (turns share
// nothing but the annotation cache).
//
//   Turn t;  // t.s = the stored session, t.new_turn, t.deadline
//   TTR_RETURN_IF_ERROR(runner.Apply(request, t));  // t.s updated, t.say set
#ifndef TTR_SERVICES_SESSION_TURN_RUNNER_H_
#define TTR_SERVICES_SESSION_TURN_RUNNER_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "services/session/backends.h"
#include "services/session/conversation.h"
#include "services/session/deployment_map.h"
#include "services/session/planner.h"
#include "services/session/resolver_options.h"
#include "services/session/scene_annotation.h"
#include "services/session/session_ids.h"
#include "services/session/turn.h"
#include "ttr/v1/dialogue.pb.h"
#include "ttr/v1/session.pb.h"

namespace session {

class TurnRunner {
 public:
  // None of the pointers are owned; all must outlive the runner.
  TurnRunner(const ResolverOptions& options, const Backends* backends, const DeploymentMap* map,
             RandomSource* random, common::Clock* clock);

  // Applies `request` (validated; its turn number checked) to `t`.
  // FAILED_PRECONDITION for a turn that does not fit the session's state.
  absl::Status Apply(const ttr::v1::ResolveRequest& request, Turn& t);

 private:
  absl::Status Instruct(const ttr::v1::Instruct& instruct, Turn& t);
  // After the parse: what the robot says or asks when the task is planned.
  absl::Status StartTask(const ttr::v1::Instruct& instruct, Turn& t);
  // Captions (unless the scene's work started already) and grounds `scene`.
  absl::Status Observe(const ttr::v1::Scene& scene, Turn& t);
  absl::Status Answer(const std::string& text, Turn& t);
  // Carries out the step the conversation decided.
  absl::Status Carry(const Step& step, Turn& t);
  absl::Status GroundDescription(Turn& t);
  absl::Status GroundTo(int candidate, Turn& t);
  absl::Status AskQuestion(int attempt, Turn& t);
  // Asks for a description in the words of `saying` (ASK_DESCRIPTION[_AGAIN], ASK_OBJECT).
  absl::Status AskForDescription(int attempt, ttr::v1::Saying saying, Turn& t);
  // The description names no object ("bring me that"): asks which object is meant.
  absl::Status AskForObject(Turn& t);
  // Waits for a scene, saying what the robot will look for and where.
  absl::Status LookFor(Turn& t);
  // Ends the conversation for `cause` and says so.
  absl::Status Abort(AbortCause cause, const std::string& detail, Turn& t);
  // Has dialogue word `request` (SayResponse on the turn's arena) and sets t.say.
  absl::StatusOr<const ttr::v1::SayResponse*> Say(const ttr::v1::SayRequest& request, Turn& t);
  // Plans from `start` and stores the plan in the session.
  absl::Status Replan(StartLocation start, Turn& t);

  const ResolverOptions options_;
  const Backends* const backends_;
  const DeploymentMap* const map_;
  RandomSource* const random_;
  SceneAnnotator scenes_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_TURN_RUNNER_H_
