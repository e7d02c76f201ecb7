#include "planning/planner_factory.h"

#include <stdexcept>

#include "common/invalid_config.h"

namespace autopath::planning {

const char* ToString(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kLattice: return "lattice";
    case PlannerKind::kHybrid: return "hybrid";
    case PlannerKind::kAitStar: return "aitstar";
    case PlannerKind::kBitStar: return "bitstar";
  }
  return "unknown";
}

const std::map<std::string, PlannerKind>& PlannerKindNames() {
  static const std::map<std::string, PlannerKind> kNames = [] {
    std::map<std::string, PlannerKind> names;
    for (PlannerKind k : {PlannerKind::kLattice, PlannerKind::kHybrid, PlannerKind::kAitStar, PlannerKind::kBitStar}) {
      names[ToString(k)] = k;
    }
    return names;
  }();
  return kNames;
}

// A budget over a minute is no planning budget for a car (the stacks replan every few seconds).
bool PlannerSpec::IsValid(std::string* error) const {
  if (!InRange(error, "PlannerSpec", "time_budget_s", time_budget_s, Range::OpenClosed(0.0, 60.0))) return false;
  switch (kind) {
    case PlannerKind::kLattice: return lattice.IsValid(error);
    case PlannerKind::kHybrid: return hybrid.IsValid(error);
    case PlannerKind::kAitStar:
    case PlannerKind::kBitStar: return ompl.IsValid(error);
  }
  return true;
}

std::unique_ptr<Planner> MakePlanner(const PlannerSpec& spec, const PlanningInputs& in) {
  std::string error;
  if (!spec.IsValid(&error)) throw std::invalid_argument(error);
  switch (spec.kind) {
    case PlannerKind::kLattice:
      return std::make_unique<LatticePlanner>(*in.graph, *in.index, *in.checker, in.vehicle, in.lattice, spec.lattice);
    case PlannerKind::kHybrid:
      return std::make_unique<HybridPlanner>(*in.graph, *in.index, *in.checker, in.vehicle, in.lattice, spec.hybrid);
    case PlannerKind::kAitStar:
    case PlannerKind::kBitStar: {
      OmplBaselineConfig ompl = spec.ompl;
      ompl.planner = spec.kind == PlannerKind::kAitStar ? OmplPlanner::kAitStar : OmplPlanner::kBitStar;
      return std::make_unique<OmplBaseline>(*in.index, *in.checker, in.vehicle, in.lattice, ompl);
    }
  }
  throw std::invalid_argument("MakePlanner: unknown planner kind");
}

}  // namespace autopath::planning
