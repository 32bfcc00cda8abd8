// The calibration's planning (calibration_search.h): its steps, the seeds of their runs and its
// end. The grid's judgement is calibration_grid.cpp, the runs near the root calibration_rounds.cpp.
//
// Seeds: the grid takes the seeds asked (a committed run of the same scene is then found and
// reused); every other run, and every repeat at a value, takes a seed no run of the search has had,
// so no two runs share a fill; the answer's own runs take the seeds asked again.

#include "calibrate/calibration_search.h"

#include <algorithm>
#include <cmath>

#include "common/text_format.h"

namespace repose {

bool LogScale(const SearchSettings& s) { return s.lo > 0.0 && s.hi >= 10.0 * s.lo; }

double CalibrationSearch::Snap(double value) { return SnapValue(value); }

CalibrationSearch::CalibrationSearch(SearchSettings settings) : mSettings(std::move(settings)) {
  std::uint64_t top = 0;
  for (const std::uint64_t s : mSettings.seeds) top = std::max(top, s);
  mNextSeed = top + 1;
  mWindowLo = U(mSettings.lo), mWindowHi = U(mSettings.hi);
}

double CalibrationSearch::U(double value) const { return LogScale(mSettings) ? std::log10(value) : value; }
double CalibrationSearch::FromU(double u) const { return LogScale(mSettings) ? std::pow(10.0, u) : u; }

std::uint64_t CalibrationSearch::NewSeed() { return mNextSeed++; }

void CalibrationSearch::AddKnownRuns(const std::vector<SearchRun>& runs) {
  for (SearchRun r : runs) {
    r.phase = "known";
    mHistory.push_back(r);
  }
  mKnown = mHistory.size();
}

ResponseModel CalibrationSearch::Model() const {
  ModelSettings m;
  m.logScale = LogScale(mSettings);
  m.uMin = U(mSettings.lo), m.uMax = U(mSettings.hi);
  m.windowLo = mWindowLo, m.windowHi = mWindowHi;
  m.targetDeg = mSettings.targetDeg, m.targetSdDeg = mSettings.targetSdDeg;
  m.priorFull = mSettings.priorFull, m.priorCheap = mSettings.priorCheap;
  return ResponseModel(mHistory, m);
}

SearchStep CalibrationSearch::Evaluate(std::vector<double> values, EFidelity level, int seedsEach, std::string phase) {
  SearchStep step;
  step.fidelity = level;
  step.phase = std::move(phase);
  for (const double v : values) {
    for (int k = 0; k < seedsEach; ++k) {
      const bool asked = step.phase == "answer" || (step.phase == "grid" && mPhase == EPhase::Grid && mGridValues.empty());
      const std::uint64_t seed = asked ? mSettings.seeds[static_cast<std::size_t>(k) % mSettings.seeds.size()] : NewSeed();
      step.runs.push_back({Snap(v), seed});
    }
  }
  if (step.phase != "answer") mSearchRuns += static_cast<int>(step.runs.size());
  return step;
}

SearchStep CalibrationSearch::Start() {
  mGridLevel = mSettings.cheap ? EFidelity::Cheap : EFidelity::Full;
  const int n = std::max(3, mSettings.gridPoints);
  const double a = U(mSettings.lo), b = U(mSettings.hi);
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(Snap(FromU(a + (b - a) * i / (n - 1))));
  const int seeds = std::min<int>(mSettings.gridSeeds, static_cast<int>(mSettings.seeds.size()));
  SearchStep step = Evaluate(values, mGridLevel, std::max(1, seeds), "grid");
  mGridValues = values;
  return step;
}

std::string CalibrationSearch::Curve() const {
  std::vector<CalibrationPoint> points = GroupRuns(mHistory);
  std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
  std::string text;
  for (const CalibrationPoint& p : points) {
    text += (text.empty() ? "" : "; ") + FormatG(p.value, 6) + ": ";
    text += p.anglesDeg.empty() ? std::string("no angle") : Format("%.2f deg", p.MeanDeg());
    if (p.anglesDeg.size() > 1) text += " (" + std::to_string(p.anglesDeg.size()) + " runs)";
    if (p.fidelity == EFidelity::Cheap) text += " (cheap)";
  }
  return text;
}

SearchStep CalibrationSearch::Fail(std::string error) const {
  SearchStep step;
  step.kind = SearchStep::EKind::Error;
  step.error = std::move(error) + ". The angle so far: " + Curve();
  return step;
}

SearchStep CalibrationSearch::Next(const std::vector<SearchRun>& made) {
  for (const SearchRun& r : made) {
    // A known run of the very same scene is this run: it counts once.
    const auto same = std::find_if(mHistory.begin(), mHistory.begin() + static_cast<std::ptrdiff_t>(mKnown), [&](const SearchRun& k) {
      return k.value == r.value && k.fidelity == r.fidelity && k.seed == r.seed;
    });
    if (same != mHistory.begin() + static_cast<std::ptrdiff_t>(mKnown)) mHistory.erase(same), --mKnown;
    mHistory.push_back(r);
  }
  switch (mPhase) {
    case EPhase::Grid: return AfterGrid();
    case EPhase::Locate: return Locate();
    case EPhase::Rounds: return Round();
    case EPhase::Answer: {
      for (const SearchRun& r : made) {
        if (r.angleDeg) mAnswer->ownAnglesDeg.push_back(*r.angleDeg);
        else ++mAnswer->ownBroke;
      }
      mPhase = EPhase::Done;
      break;
    }
    case EPhase::Done: break;
  }
  SearchStep done;
  done.kind = SearchStep::EKind::Done;
  return done;
}

SearchStep CalibrationSearch::AnswerRuns(std::string reason, bool converged, bool planScatter) {
  const ResponseModel model = Model();
  const ScatterPrior* scatter = planScatter && mPlanScatter ? &*mPlanScatter : nullptr;
  std::optional<CalibrationAnswer> answer =
      model.Answer(static_cast<int>(mSettings.seeds.size()), 0.5 * (mWindowLo + mWindowHi), scatter);
  if (!answer) {
    return Fail("the runs at the scene's own settings give no value for the target (" + reason +
                "): their fit has no root in the range that the scatter allows");
  }
  answer->converged = converged;
  answer->stopReason = std::move(reason);
  mAnswer = answer;
  mPhase = EPhase::Answer;
  return Evaluate({answer->value}, EFidelity::Full, static_cast<int>(mSettings.seeds.size()), "answer");
}

SearchStep CalibrationSearch::Stop(const std::string& reason) {
  if (mPhase == EPhase::Grid) return Fail("stopped (" + reason + ") before the grid bracketed the target");
  if (mPhase == EPhase::Answer || mPhase == EPhase::Done) {
    SearchStep done;
    done.kind = SearchStep::EKind::Done;
    return done;
  }
  return AnswerRuns(reason, false, false);
}

}  // namespace repose
