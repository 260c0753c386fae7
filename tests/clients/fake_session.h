// Test double of ttr.v1.SessionService with a fixed script, for the client tests:
//   Instruct with a scene of >= 2 regions -> AA question offering regions 0 and 1;
//   Instruct with 1 region -> plan grounded on it; without a scene -> AWAITING_SCENE
//   with an incomplete plan;
//   Observe -> as Instruct with that scene; Answer containing "left"/"first" ->
//   plan on candidate 0, any other answer -> plan on candidate 1; Cancel -> ABORTED.
// Turn numbers follow the contract: a request must carry the robot's last turn;
// an identical retry of the last turn returns the stored response; anything else
// stale gets FAILED_PRECONDITION. FailNext(n) makes the next n Resolve calls fail
// with UNAVAILABLE before they are applied. Thread-safe.
#ifndef TTR_TESTS_CLIENTS_FAKE_SESSION_H_
#define TTR_TESTS_CLIENTS_FAKE_SESSION_H_

#include <map>
#include <string>

#include <grpcpp/grpcpp.h>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "ttr/v1/session.grpc.pb.h"

namespace testing_util {

class FakeSessionService final : public ttr::v1::SessionService::CallbackService {
 public:
  void FailNext(int n) {
    absl::MutexLock lock(&mu_);
    fail_next_ = n;
  }
  int resolve_calls() const {
    absl::MutexLock lock(&mu_);
    return resolve_calls_;
  }
  int applied_turns() const {
    absl::MutexLock lock(&mu_);
    return applied_turns_;
  }

  grpc::ServerUnaryReactor* Resolve(grpc::CallbackServerContext* context,
                                    const ttr::v1::ResolveRequest* request,
                                    ttr::v1::ResolveResponse* response) override {
    grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
    reactor->Finish(Apply(*request, response));
    return reactor;
  }
  grpc::ServerUnaryReactor* GetSession(grpc::CallbackServerContext* context,
                                       const ttr::v1::GetSessionRequest* request,
                                       ttr::v1::SessionInfo* response) override {
    grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
    absl::MutexLock lock(&mu_);
    auto it = robots_.find(request->robot_id());
    if (it == robots_.end()) {
      reactor->Finish(grpc::Status(grpc::StatusCode::NOT_FOUND, "no session"));
    } else {
      response->set_robot_id(request->robot_id());
      response->set_turn(it->second.last_response.turn());
      response->set_session_state(it->second.last_response.session_state());
      reactor->Finish(grpc::Status::OK);
    }
    return reactor;
  }
  grpc::ServerUnaryReactor* EndSession(grpc::CallbackServerContext* context,
                                       const ttr::v1::EndSessionRequest* request,
                                       ttr::v1::EndSessionResponse* response) override {
    grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
    absl::MutexLock lock(&mu_);
    response->set_existed(robots_.erase(request->robot_id()) > 0);
    reactor->Finish(grpc::Status::OK);
    return reactor;
  }

 private:
  struct Robot {
    std::string last_request;  // Serialized.
    ttr::v1::ResolveResponse last_response;
    ttr::v1::Scene scene;
  };

  static void Ground(const ttr::v1::Scene& scene, int pick, ttr::v1::ResolveResponse* r) {
    const auto& regions = scene.regions().regions();
    for (int i = 0; i < regions.size() && i < 2; ++i) {
      ttr::v1::Candidate* c = r->add_candidates();
      *c->mutable_box() = regions[i].box();
      c->set_caption(regions[i].caption());
      c->set_score(0.9f - 0.1f * static_cast<float>(i));
      c->add_region_indices(i);
    }
    if (pick < 0) {
      r->set_state(ttr::v1::AMBIGUITY_STATE_AA);
      r->set_session_state(ttr::v1::SESSION_STATE_AWAITING_ANSWER);
      ttr::v1::Question* q = r->mutable_question();
      q->set_text("I see two of them. Which one: the left one or the right one?");
      q->set_expected_answer(ttr::v1::ANSWER_KIND_CHOICE);
      q->set_state(ttr::v1::AMBIGUITY_STATE_AA);
      for (int i = 0; i < 2; ++i) {
        q->add_options()->set_candidate_index(i);
        q->mutable_options(i)->set_label(i == 0 ? "the left one" : "the right one");
      }
      r->set_say(q->text());
      return;
    }
    if (r->candidates_size() == 0) {
      r->set_state(ttr::v1::AMBIGUITY_STATE_NF);
      r->set_session_state(ttr::v1::SESSION_STATE_ABORTED);
      r->set_abort_reason("nothing seen");
      return;
    }
    if (r->state() == ttr::v1::AMBIGUITY_STATE_UNSPECIFIED) r->set_state(ttr::v1::AMBIGUITY_STATE_NQ);
    r->set_session_state(ttr::v1::SESSION_STATE_GROUNDED);
    ttr::v1::PlanAction* pick_up = r->mutable_plan()->add_actions();
    pick_up->set_type(ttr::v1::ACTION_TYPE_PICK_UP);
    ttr::v1::ActionArgument* arg = pick_up->add_arguments();
    arg->set_role(ttr::v1::ROLE_OBJECT);
    arg->set_text("the cup");
    arg->set_grounded(true);
    *arg->mutable_object() = r->candidates(std::min(pick, r->candidates_size() - 1));
    r->mutable_plan()->set_complete(true);
    r->set_say("OK, I will bring it.");
  }

  grpc::Status Apply(const ttr::v1::ResolveRequest& request, ttr::v1::ResolveResponse* response) {
    absl::MutexLock lock(&mu_);
    ++resolve_calls_;
    if (fail_next_ > 0) {
      --fail_next_;
      return grpc::Status(grpc::StatusCode::UNAVAILABLE, "fake: try again");
    }
    Robot& robot = robots_[request.robot_id()];
    const std::string bytes = request.SerializeAsString();
    if (!robot.last_request.empty() && bytes == robot.last_request) {
      *response = robot.last_response;  // An identical retry: the stored response.
      return grpc::Status::OK;
    }
    if (request.turn() != robot.last_response.turn()) {
      return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION,
                          absl::StrCat("turn: ", request.turn(), " is stale; the session is at ",
                                       robot.last_response.turn()));
    }
    response->set_session_id(absl::StrCat("s-", request.robot_id()));
    response->set_turn(robot.last_response.turn() + 1);
    if (request.has_instruct() || request.has_observe()) {
      const ttr::v1::Scene* scene = request.has_instruct() ? (request.instruct().has_scene()
                                                                  ? &request.instruct().scene()
                                                                  : nullptr)
                                                           : &request.observe().scene();
      if (scene == nullptr) {
        response->set_session_state(ttr::v1::SESSION_STATE_AWAITING_SCENE);
        response->set_say("I will go and look.");
        // Like the real service: the plan so far, its object not yet grounded.
        ttr::v1::PlanAction* localize = response->mutable_plan()->add_actions();
        localize->set_type(ttr::v1::ACTION_TYPE_LOCALIZE);
        localize->add_arguments()->set_text("the cup");
        response->mutable_plan()->set_complete(false);
      } else {
        robot.scene = *scene;
        Ground(*scene, scene->regions().regions_size() >= 2 ? -1 : 0, response);
      }
    } else if (request.has_answer()) {
      const std::string& text = request.answer().text();
      response->set_state(ttr::v1::AMBIGUITY_STATE_AA);
      Ground(robot.scene, absl::StrContains(text, "left") || absl::StrContains(text, "first") ? 0 : 1,
             response);
    } else {
      response->set_session_state(ttr::v1::SESSION_STATE_ABORTED);
      response->set_abort_reason(request.cancel().reason().empty() ? "cancelled"
                                                                    : request.cancel().reason());
    }
    robot.last_request = bytes;
    robot.last_response = *response;
    ++applied_turns_;
    return grpc::Status::OK;
  }

  mutable absl::Mutex mu_;
  std::map<std::string, Robot> robots_ ABSL_GUARDED_BY(mu_);
  int fail_next_ ABSL_GUARDED_BY(mu_) = 0;
  int resolve_calls_ ABSL_GUARDED_BY(mu_) = 0;
  int applied_turns_ ABSL_GUARDED_BY(mu_) = 0;
};

}  // namespace testing_util

#endif  // TTR_TESTS_CLIENTS_FAKE_SESSION_H_
