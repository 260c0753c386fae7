// The working state of one Resolve turn, shared by the stages that apply it
// (scene_annotation.h, turn_runner.h). Owned by one worker thread; not
// thread-safe.
#ifndef TTR_SERVICES_SESSION_TURN_H_
#define TTR_SERVICES_SESSION_TURN_H_

#include <memory>
#include <string>

#include "absl/time/time.h"
#include "common/arena_allocator.h"
#include "google/protobuf/arena.h"
#include "services/session/scene_annotation.h"
#include "ttr/v1/grounding.pb.h"
#include "ttr/v1/session.pb.h"

namespace session {

struct Turn {
  std::string robot_id;               // Whose turn it is.
  ttr::v1::StoredSession s;           // The session being updated (a copy of the stored one).
  int64_t new_turn = 0;               // The turn number this response gets.
  absl::Time deadline;                // Of the whole turn.
  std::string say;                    // What the robot says.
  // The turn's downstream requests and responses (a 60-region scene with class
  // vectors is thousands of small messages): freed at once when the turn ends.
  google::protobuf::Arena arena{common::TurnArenaOptions()};
  template <typename T>
  T* New() {
    return google::protobuf::Arena::CreateMessage<T>(&arena);
  }
  // The description's annotation when ParseInstruction returned it (on the arena).
  ttr::v1::AnnotatedPhrase* description = nullptr;
  // This turn's GroundRequest once sent (on the arena): its regions are the
  // scene's regions as grounding saw them, lent to the dialogue requests that
  // follow (dialogue_requests.h).
  ttr::v1::GroundRequest* ground = nullptr;
  // Scene calls in flight (declared after the arena: destroyed, and so waited
  // for, before it).
  std::unique_ptr<SceneWork> scene;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_TURN_H_
