#include "core/task/regrasp_planner.h"

namespace inhand {
namespace {

RegraspAction Make(int id, std::string_view name, ActionKind kind, RegraspState entry,
                   RegraspState output, Finger explorer) {
  RegraspAction a;
  a.id = id;
  a.name = name;
  a.kind = kind;
  a.entry = entry;
  a.output = output;
  a.explorer = id == 1 ? -1 : Index(explorer);
  for (Finger f : kAllFingers) {
    const int i = Index(f);
    const bool exploring = i == a.explorer && kind != ActionKind::kGrip;
    a.during[i] = {true, exploring ? FingerRole::kExplore : FingerRole::kGrip};
    a.rotating[i] = kind == ActionKind::kRotate && i != a.explorer;
  }
  return a;
}

// the actions of one period by its explorer (canonical finger order T, F, M, R): exploration,
// rotation, grip
constexpr std::array<std::array<int, 3>, kNumFingers> kPeriod = {
    {{13, 11, 12}, {10, 8, 9}, {7, 5, 6}, {4, 2, 3}}};

}  // namespace

const std::array<RegraspAction, 13>& RegraspActions() {
  using enum ActionKind;
  using enum RegraspState;
  constexpr Finger T = Finger::kThumb, F = Finger::kFore, M = Finger::kMiddle, R = Finger::kRing;
  static const std::array<RegraspAction, 13> table = {
      Make(1, "A1 TFMR Rotate", kRotate, kS1, kS1, T),
      Make(2, "A2 TFM Rotate", kRotate, kS2, kS2, R),
      Make(3, "A3 R Grip", kGrip, kS2, kS1, R),
      Make(4, "A4 R Exploration", kExplore, kS1, kS2, R),
      Make(5, "A5 TFR Rotate", kRotate, kS3, kS3, M),
      Make(6, "A6 M Grip", kGrip, kS3, kS1, M),
      Make(7, "A7 M Exploration", kExplore, kS1, kS3, M),
      Make(8, "A8 TMR Rotate", kRotate, kS4, kS4, F),
      Make(9, "A9 F Grip", kGrip, kS4, kS1, F),
      Make(10, "A10 F Exploration", kExplore, kS1, kS4, F),
      Make(11, "A11 FMR Rotate", kRotate, kS5, kS5, T),
      Make(12, "A12 T Grip", kGrip, kS5, kS1, T),
      Make(13, "A13 T Exploration", kExplore, kS1, kS5, T),
  };
  return table;
}

int ExplorerOf(RegraspState state) {
  switch (state) {
    case RegraspState::kS2:
      return Index(Finger::kRing);
    case RegraspState::kS3:
      return Index(Finger::kMiddle);
    case RegraspState::kS4:
      return Index(Finger::kFore);
    case RegraspState::kS5:
      return Index(Finger::kThumb);
    default:
      return -1;
  }
}

void RegraspPlanner::Start() {
  plan_.clear();
  // per period: (A1), exploration, rotation, grip
  const int periods = config_.periods > 0 ? config_.periods : kNumFingers * config_.cycles;
  for (int k = 0; k < periods; ++k) {
    const auto& s = kPeriod[config_.order[k % kNumFingers]];
    if (config_.rotate_in_s1) plan_.push_back(1);
    plan_.insert(plan_.end(), s.begin(), s.end());
  }
  step_ = 0;
  state_ = RegraspState::kS1;
  visited_ = {RegraspState::kS1};
  done_ = plan_.empty();
  reactions_ = 0;
  periods_done_ = 0;
  next_reaction_.fill(0);
}

bool RegraspPlanner::React(int finger) {
  if (done_ || finger < 0 || finger >= kNumFingers) return false;
  if (periods_done_ < next_reaction_[finger]) return false;  // once per cycle
  // the running period's explorer has just moved (or moves) to its comfortable contact
  if (action().explorer == finger) return false;
  // the running period ends with its grip (S1), or with A1
  size_t end = step_;
  while (end + 1 < plan_.size() && RegraspActions()[plan_[end] - 1].kind != ActionKind::kGrip &&
         plan_[end] != 1)
    ++end;
  const auto& period = kPeriod[finger];
  if (end + 1 < plan_.size() && plan_[end + 1] == period[0]) return false;  // next anyway
  plan_.insert(plan_.begin() + static_cast<std::ptrdiff_t>(end + 1), period.begin(), period.end());
  next_reaction_[finger] = periods_done_ + kNumFingers;
  ++reactions_;
  return true;
}

bool RegraspPlanner::Update(const RegraspEvents& e) {
  if (done_) return false;
  const RegraspAction& a = action();
  bool guard = false;
  switch (a.kind) {
    case ActionKind::kExplore:
      guard = e.explorer_settled || e.timeout;
      break;
    case ActionKind::kRotate:
      guard = e.motion_done && (a.explorer < 0 || e.explorer_at_goal || e.timeout);
      break;
    case ActionKind::kGrip:
      guard = e.grip_settled || e.timeout;
      break;
  }
  if (!guard) return false;
  if (a.kind == ActionKind::kGrip) ++periods_done_;
  if (a.output != state_) visited_.push_back(a.output);
  state_ = a.output;
  if (++step_ >= plan_.size()) {
    done_ = true;
    step_ = plan_.size() - 1;
  }
  return true;
}

}  // namespace inhand
