#include "services/session/planner.h"

#include <algorithm>
#include <deque>
#include <map>

#include "absl/strings/str_cat.h"

namespace session {
namespace {

// A fact is a predicate over role symbols; "here" is the robot's start place.
using Fact = std::string;
using State = std::set<Fact>;

constexpr char kHere[] = "here";

std::string Sym(RoleKind r) {
  switch (r) {
    case RoleKind::kObject: return "object";
    case RoleKind::kBeneficiary: return "beneficiary";
    case RoleKind::kSource: return "source";
    case RoleKind::kGoal: return "goal";
    case RoleKind::kDevice: return "device";
    case RoleKind::kState: return "state";
    case RoleKind::kArea: return "area";
  }
  return "?";
}

Fact F(const std::string& predicate, const std::string& a, const std::string& b = "") {
  return b.empty() ? absl::StrCat(predicate, "(", a, ")") : absl::StrCat(predicate, "(", a, ",", b, ")");
}

// A ground operator: an action template instantiated with role symbols.
struct Operator {
  PlanStep step;
  std::vector<Fact> pre, add, del;
};

Operator Op(ActionKind action, std::vector<RoleKind> roles, std::vector<Fact> pre,
            std::vector<Fact> add, std::vector<Fact> del) {
  Operator op;
  op.step.action = action;
  op.step.roles = std::move(roles);
  op.pre = std::move(pre);
  op.add = std::move(add);
  op.del = std::move(del);
  return op;
}

struct Domain {
  State initial;
  std::vector<Fact> goal;
  std::vector<Operator> operators;
};

bool Has(const std::set<RoleKind>& s, RoleKind r) { return s.count(r) > 0; }

// INVALID_ARGUMENT when a role the task needs is missing.
absl::Status RequireRoles(const PlanningProblem& p) {
  auto require = [&](RoleKind r, const char* task) -> absl::Status {
    if (!Has(p.roles, r)) {
      return absl::InvalidArgumentError(
          absl::StrCat("plan: a ", task, " task needs the ", Sym(r), " argument"));
    }
    return absl::OkStatus();
  };
  absl::Status s;
  switch (p.task) {
    case TaskKind::kPlacing: s = require(RoleKind::kGoal, "placing"); break;
    case TaskKind::kMotion: s = require(RoleKind::kGoal, "motion"); break;
    case TaskKind::kChangeState: s = require(RoleKind::kDevice, "change_state"); break;
    default: break;
  }
  if (s.ok() && p.task != TaskKind::kMotion && p.task != TaskKind::kChangeState) {
    s = require(RoleKind::kObject, p.task == TaskKind::kBringing    ? "bringing"
                                   : p.task == TaskKind::kTaking    ? "taking"
                                   : p.task == TaskKind::kPlacing   ? "placing"
                                   : p.task == TaskKind::kSearching ? "searching"
                                                                    : "check_state");
  }
  return s;
}

// What the templates are instantiated over.
struct Symbols {
  bool is_device_task = false;  // change_state: the thing is a device.
  RoleKind thing = RoleKind::kObject;  // The thing the task is about...
  std::string thing_place = kHere;     // ...and where it is believed to be.
  bool has_thing = false;              // Every task but motion has one.
  std::vector<RoleKind> places;  // Places the robot can move to: every location role.
};

Symbols SymbolsOf(const PlanningProblem& p) {
  Symbols y;
  y.is_device_task = p.task == TaskKind::kChangeState;
  y.thing = y.is_device_task ? RoleKind::kDevice : RoleKind::kObject;
  if (Has(p.roles, RoleKind::kSource)) y.thing_place = Sym(RoleKind::kSource);
  if (p.task == TaskKind::kSearching && Has(p.roles, RoleKind::kArea)) y.thing_place = Sym(RoleKind::kArea);
  y.has_thing = p.task != TaskKind::kMotion;
  for (RoleKind r : {RoleKind::kSource, RoleKind::kGoal, RoleKind::kBeneficiary, RoleKind::kArea}) {
    if (Has(p.roles, r)) y.places.push_back(r);
  }
  return y;
}

State InitialState(const PlanningProblem& p, const Symbols& y) {
  State initial;
  std::string start = kHere;
  if (p.start == StartLocation::kObjectLocation) {
    start = Has(p.visual, RoleKind::kGoal) && p.task == TaskKind::kMotion ? std::string(kHere)
                                                                           : y.thing_place;
  }
  initial.insert(F("at", start));
  initial.insert("hand_empty");
  // Visual places are navigable once localized.
  for (RoleKind r : y.places) {
    if (!Has(p.visual, r)) initial.insert(F("navigable", Sym(r)));
  }
  if (y.has_thing) initial.insert(F("believed_at", Sym(y.thing), y.thing_place));
  if (p.task == TaskKind::kMotion && Has(p.visual, RoleKind::kGoal)) {
    initial.insert(F("believed_at", Sym(RoleKind::kGoal), kHere));
  }
  return initial;
}

// MOVE_TO, LOCALIZE and SEARCH.
void AddMovingAndLooking(const PlanningProblem& p, const Symbols& y, std::vector<Operator>* ops) {
  // MOVE_TO(L): pre navigable(L) (or localized(L) for a visual place).
  for (RoleKind r : y.places) {
    Operator op = Op(ActionKind::kMoveTo, {r}, {}, {F("at", Sym(r))}, {});
    op.pre.push_back(Has(p.visual, r) ? F("localized", Sym(r)) : F("navigable", Sym(r)));
    for (const std::string& other : {std::string(kHere), Sym(RoleKind::kSource), Sym(RoleKind::kGoal),
                                     Sym(RoleKind::kBeneficiary), Sym(RoleKind::kArea)}) {
      if (other != Sym(r)) op.del.push_back(F("at", other));
    }
    ops->push_back(std::move(op));
  }
  // LOCALIZE(X, L): pre at(L), believed_at(X, L); add localized(X). SEARCH(O, A) for searching.
  std::vector<RoleKind> localizable;
  if (y.has_thing) localizable.push_back(y.thing);
  if (p.task == TaskKind::kMotion && Has(p.visual, RoleKind::kGoal)) localizable.push_back(RoleKind::kGoal);
  for (RoleKind x : localizable) {
    const bool thing_here = x != y.thing || y.thing_place == kHere;
    const std::string place = x == y.thing ? y.thing_place : std::string(kHere);
    std::vector<RoleKind> roles = {x};
    if (!thing_here) roles.push_back(p.task == TaskKind::kSearching ? RoleKind::kArea : RoleKind::kSource);
    ActionKind kind = p.task == TaskKind::kSearching && x == y.thing ? ActionKind::kSearch
                                                                      : ActionKind::kLocalize;
    Operator op = Op(kind, roles, {F("at", place), F("believed_at", Sym(x), place)},
                     {F("localized", Sym(x))}, {});
    if (kind == ActionKind::kSearch) op.add.push_back(F("found", Sym(x)));
    ops->push_back(std::move(op));
  }
}

// PICK_UP, PLACE, HAND_OVER, SWITCH and INSPECT.
void AddHandling(const PlanningProblem& p, const Symbols& y, std::vector<Operator>* ops) {
  if (y.has_thing && !y.is_device_task) {
    const std::string o = Sym(RoleKind::kObject);
    ops->push_back(Op(ActionKind::kPickUp, {RoleKind::kObject},
                      {F("localized", o), F("at", y.thing_place), "hand_empty"},
                      {F("holding", o)}, {"hand_empty"}));
    if (Has(p.roles, RoleKind::kGoal)) {
      const std::string g = Sym(RoleKind::kGoal);
      ops->push_back(Op(ActionKind::kPlace, {RoleKind::kObject, RoleKind::kGoal},
                        {F("holding", o), F("at", g)}, {F("placed", o, g), "hand_empty"},
                        {F("holding", o)}));
    }
    if (Has(p.roles, RoleKind::kBeneficiary)) {
      const std::string b = Sym(RoleKind::kBeneficiary);
      ops->push_back(Op(ActionKind::kHandOver, {RoleKind::kObject, RoleKind::kBeneficiary},
                        {F("holding", o), F("at", b)}, {F("handed", o, b), "hand_empty"},
                        {F("holding", o)}));
    }
  }
  if (y.is_device_task) {
    std::vector<RoleKind> roles = {RoleKind::kDevice};
    if (Has(p.roles, RoleKind::kState)) roles.push_back(RoleKind::kState);
    ops->push_back(Op(ActionKind::kSwitch, roles, {F("localized", Sym(RoleKind::kDevice))},
                      {F("switched", Sym(RoleKind::kDevice))}, {}));
  }
  if (p.task == TaskKind::kCheckState) {
    std::vector<RoleKind> roles = {RoleKind::kObject};
    if (Has(p.roles, RoleKind::kState)) roles.push_back(RoleKind::kState);
    ops->push_back(Op(ActionKind::kInspect, roles, {F("localized", Sym(RoleKind::kObject))},
                      {F("inspected", Sym(RoleKind::kObject))}, {}));
  }
}

std::vector<Fact> Goal(const PlanningProblem& p) {
  const std::string o = Sym(RoleKind::kObject);
  switch (p.task) {
    case TaskKind::kBringing:
      return {Has(p.roles, RoleKind::kBeneficiary) ? F("handed", o, Sym(RoleKind::kBeneficiary))
                                                    : F("placed", o, Sym(RoleKind::kGoal))};
    case TaskKind::kTaking: return {F("holding", o)};
    case TaskKind::kPlacing: return {F("placed", o, Sym(RoleKind::kGoal))};
    case TaskKind::kChangeState: return {F("switched", Sym(RoleKind::kDevice))};
    case TaskKind::kCheckState: return {F("inspected", o)};
    case TaskKind::kSearching: return {F("found", o)};
    case TaskKind::kMotion: return {F("at", Sym(RoleKind::kGoal))};
  }
  return {};
}

// Instantiates the action templates over the problem's symbols.
absl::StatusOr<Domain> BuildDomain(PlanningProblem p) {
  if (absl::Status s = RequireRoles(p); !s.ok()) return s;
  if (p.task == TaskKind::kBringing && !Has(p.roles, RoleKind::kBeneficiary) &&
      !Has(p.roles, RoleKind::kGoal)) {
    p.roles.insert(RoleKind::kBeneficiary);  // "bring the cup": to the speaker.
  }
  const Symbols y = SymbolsOf(p);
  Domain d;
  d.initial = InitialState(p, y);
  AddMovingAndLooking(p, y, &d.operators);
  AddHandling(p, y, &d.operators);
  d.goal = Goal(p);
  return d;
}

bool Satisfied(const State& s, const std::vector<Fact>& facts) {
  return std::all_of(facts.begin(), facts.end(), [&](const Fact& f) { return s.count(f) > 0; });
}

}  // namespace

const char* ActionKindName(ActionKind a) {
  switch (a) {
    case ActionKind::kMoveTo: return "MOVE_TO";
    case ActionKind::kLocalize: return "LOCALIZE";
    case ActionKind::kPickUp: return "PICK_UP";
    case ActionKind::kPlace: return "PLACE";
    case ActionKind::kHandOver: return "HAND_OVER";
    case ActionKind::kSwitch: return "SWITCH";
    case ActionKind::kInspect: return "INSPECT";
    case ActionKind::kSearch: return "SEARCH";
  }
  return "?";
}

std::string PlanStepString(const PlanStep& step) {
  std::string out = absl::StrCat(ActionKindName(step.action), "(");
  for (size_t i = 0; i < step.roles.size(); ++i) absl::StrAppend(&out, i ? ", " : "", Sym(step.roles[i]));
  return out + ")";
}

absl::StatusOr<std::vector<PlanStep>> MakePlan(const PlanningProblem& problem,
                                              const PlannerOptions& options) {
  absl::StatusOr<Domain> domain = BuildDomain(problem);
  if (!domain.ok()) return domain.status();
  // Breadth-first search; each node remembers its parent and the operator used.
  struct Node {
    State state;
    int parent;
    int op;
    int depth;
  };
  std::vector<Node> nodes = {{domain->initial, -1, -1, 0}};
  std::set<State> visited = {domain->initial};
  std::deque<int> frontier = {0};
  while (!frontier.empty()) {
    const int index = frontier.front();
    frontier.pop_front();
    if (Satisfied(nodes[index].state, domain->goal)) {
      std::vector<PlanStep> plan;
      for (int i = index; nodes[i].parent >= 0; i = nodes[i].parent) {
        plan.push_back(domain->operators[nodes[i].op].step);
      }
      std::reverse(plan.begin(), plan.end());
      return plan;
    }
    if (nodes[index].depth >= options.max_steps) continue;
    for (size_t k = 0; k < domain->operators.size(); ++k) {
      const Operator& op = domain->operators[k];
      if (!Satisfied(nodes[index].state, op.pre)) continue;
      State next = nodes[index].state;
      for (const Fact& f : op.del) next.erase(f);
      for (const Fact& f : op.add) next.insert(f);
      if (!visited.insert(next).second) continue;
      nodes.push_back({std::move(next), index, static_cast<int>(k), nodes[index].depth + 1});
      frontier.push_back(static_cast<int>(nodes.size()) - 1);
    }
  }
  return absl::NotFoundError(
      absl::StrCat("plan: no plan reaches the goal within ", options.max_steps, " steps"));
}

}  // namespace session
