#include "cli/plot_plan.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli/data_paths.h"
#include "collision/collision_checker.h"
#include "common/input_error.h"
#include "config/scenario_loader.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/planner_factory.h"
#include "sim/world.h"

namespace autopath::cli {
namespace {

struct PlotArgs {
  std::string scenario;
  std::string out;
  int width = 1600;
  int height = 600;
  std::optional<std::uint64_t> seed;
  double budget_s = 1.0;
};

// World to picture: one scale, y up.
struct View {
  double x0 = 0.0, y0 = 0.0, scale = 1.0;
  int height = 0;
  double X(double x) const { return (x - x0) * scale; }
  double Y(double y) const { return height - (y - y0) * scale; }
};

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  void Add(const Vec2& p) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  bool empty() const { return !(x1 >= x0); }
};

void SetColour(cairo_t* cr, unsigned rgb, double alpha = 1.0) {
  cairo_set_source_rgba(cr, ((rgb >> 16) & 255) / 255.0, ((rgb >> 8) & 255) / 255.0, (rgb & 255) / 255.0, alpha);
}

void Polyline(cairo_t* cr, const View& v, const std::vector<Vec2>& pts) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i == 0) cairo_move_to(cr, v.X(pts[i].x()), v.Y(pts[i].y()));
    else cairo_line_to(cr, v.X(pts[i].x()), v.Y(pts[i].y()));
  }
}

std::vector<Vec2> Positions(const std::vector<Pose2>& poses) {
  std::vector<Vec2> out;
  for (const Pose2& p : poses) out.push_back(p.position());
  return out;
}

// A rectangle of `length` x `width` centred `ahead` in front of `pose`, as a closed path.
void Rectangle(cairo_t* cr, const View& v, const Pose2& pose, double ahead, double length, double width) {
  const std::vector<Vec2> corners = {pose.Transform(ahead + 0.5 * length, 0.5 * width), pose.Transform(ahead - 0.5 * length, 0.5 * width),
                                     pose.Transform(ahead - 0.5 * length, -0.5 * width), pose.Transform(ahead + 0.5 * length, -0.5 * width)};
  Polyline(cr, v, corners);
  cairo_close_path(cr);
}

void Dot(cairo_t* cr, const View& v, const Vec2& p, double radius_px) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, v.X(p.x()), v.Y(p.y()), radius_px, 0.0, 2.0 * M_PI);
}

// One hybrid plan of the scenario with its trace, and what it was planned on.
struct Plotted {
  scenario::Scenario scenario;
  map::RoadMap map;
  planning::PlanResult plan;
};

Plotted PlanOnce(const PlotArgs& args) {
  Plotted p;
  p.scenario = config::LoadScenario(ResolveScenario(args.scenario, "SCENARIO"));
  const scenario::Scenario& sc = p.scenario;
  const VehicleParams vehicle;
  const planning::LatticeConfig lattice_config;
  p.map = sim::BuildMap(sc);
  const map::MapIndex index(p.map);
  collision::CollisionChecker checker(vehicle, collision::CollisionConfig{});
  checker.SetObstacles(sc.obstacles);
  const planning::LatticeGraph graph = planning::BuildLattice(p.map, vehicle, lattice_config);
  planning::PlannerSpec spec;
  spec.kind = planning::PlannerKind::kHybrid;
  spec.time_budget_s = args.budget_s;
  spec.hybrid.seed = args.seed.value_or(sc.seed);
  spec.hybrid.record_trace = true;
  const std::unique_ptr<planning::Planner> planner =
      planning::MakePlanner(spec, {&graph, &index, &checker, vehicle, lattice_config});
  planner->SetDestination(planning::DestinationOf(sc.goal));
  p.plan = planner->Plan(sc.start, spec.Budget());
  return p;
}

// The view: the start, the goal and the search (focused samples, checked edges, blocked nodes, the path), with
// the obstacles and the lane boundaries near them, not the whole map (a real map's is kilometres).
View ViewOf(const Plotted& p, int width, int height) {
  const planning::PlanTrace& trace = *p.plan.trace;
  Box search;
  search.Add(p.scenario.start.position());
  search.Add(p.scenario.goal.pose.position());
  for (const Pose2& q : trace.invalid_nodes) search.Add(q.position());
  for (const planning::TracedSample& t : trace.samples) {
    if (!t.uniform) search.Add(t.pose.position());   // uniform samples cover the whole map
  }
  for (const planning::TracedEdge& e : trace.edges_checked) {
    for (const Pose2& q : e.poses) search.Add(q.position());
  }
  for (const planning::PathPoint& q : p.plan.path) search.Add(q.pose.position());
  constexpr double kNear = 10.0;
  const auto near = [&](const Vec2& q) {
    return q.x() >= search.x0 - kNear && q.x() <= search.x1 + kNear && q.y() >= search.y0 - kNear && q.y() <= search.y1 + kNear;
  };
  Box box = search;
  for (const Obstacle& o : p.scenario.obstacles) {
    if (near(o.pose.position())) box.Add(o.pose.position());
  }
  for (const map::Lane& lane : p.map.lanes) {   // the road's width about the search
    for (const std::vector<Vec2>* line : {&lane.left.points, &lane.right.points}) {
      for (const Vec2& q : *line) {
        if (near(q)) box.Add(q);
      }
    }
  }
  box.x0 -= 2.0, box.x1 += 2.0, box.y0 -= 2.0, box.y1 += 2.0;
  const double scale = std::min(width / (box.x1 - box.x0), height / (box.y1 - box.y0));
  View v;
  v.scale = scale;
  v.height = height;
  v.x0 = 0.5 * (box.x0 + box.x1) - 0.5 * width / scale;
  v.y0 = 0.5 * (box.y0 + box.y1) - 0.5 * height / scale;
  return v;
}

// The lane boundaries by line type; `px` is a line about 6 cm wide.
void DrawLanes(cairo_t* cr, const View& v, const map::RoadMap& map, double px) {
  const double dash[] = {3.0 * v.scale, 6.0 * v.scale};
  const double dot[] = {0.5 * v.scale, 1.5 * v.scale};
  for (const map::Lane& lane : map.lanes) {
    for (const map::Boundary* b : {&lane.left, &lane.right}) {
      switch (b->type) {
        case map::LineType::kDashed: cairo_set_dash(cr, dash, 2, 0.0); SetColour(cr, 0x555555); cairo_set_line_width(cr, 2 * px); break;
        case map::LineType::kSolid: cairo_set_dash(cr, nullptr, 0, 0.0); SetColour(cr, 0x333333); cairo_set_line_width(cr, 2 * px); break;
        case map::LineType::kRoadEdge: cairo_set_dash(cr, nullptr, 0, 0.0); SetColour(cr, 0x111111); cairo_set_line_width(cr, 4 * px); break;
        case map::LineType::kCurb: cairo_set_dash(cr, nullptr, 0, 0.0); SetColour(cr, 0x8a6d3b); cairo_set_line_width(cr, 4 * px); break;
        case map::LineType::kVirtual: cairo_set_dash(cr, dot, 2, 0.0); SetColour(cr, 0x999999); cairo_set_line_width(cr, px); break;
      }
      Polyline(cr, v, b->points);
      cairo_stroke(cr);
    }
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void DrawObstacles(cairo_t* cr, const View& v, const std::vector<Obstacle>& obstacles) {
  for (const Obstacle& o : obstacles) {
    if (ShapeOf(o.kind) == ObstacleShape::kCylinder) {
      Dot(cr, v, o.pose.position(), o.radius_m * v.scale);
    } else if (ShapeOf(o.kind) == ObstacleShape::kPolygon) {
      Polyline(cr, v, ToWorld(o, o.outline));
      cairo_close_path(cr);
    } else {
      Rectangle(cr, v, o.pose, 0.0, o.length_m, o.width_m);
    }
    SetColour(cr, 0xf08c00);
    cairo_fill(cr);
  }
}

// The edges checked, the samples and the invalid nodes.
void DrawSearch(cairo_t* cr, const View& v, const planning::PlanTrace& trace, double px) {
  for (const planning::TracedEdge& e : trace.edges_checked) {
    SetColour(cr, e.in_collision ? (e.to_sample ? 0xff8fb0 : 0xd01010) : (e.to_sample ? 0x7fb8e6 : 0x909090), 0.8);
    cairo_set_line_width(cr, px);
    Polyline(cr, v, Positions(e.poses));
    cairo_stroke(cr);
  }
  for (const planning::TracedSample& s : trace.samples) {
    SetColour(cr, s.uniform ? 0x2a9d3a : s.retracted ? 0x8e44ad : 0x1f5fbf);
    Dot(cr, v, s.pose.position(), std::max(1.5, 0.12 * v.scale));
    cairo_fill(cr);
  }
  cairo_set_line_width(cr, std::max(1.0, 0.08 * v.scale));
  for (const Pose2& p : trace.invalid_nodes) {
    SetColour(cr, 0xd01010);
    Dot(cr, v, p.position(), std::max(2.5, 0.3 * v.scale));
    cairo_stroke(cr);
  }
}

// The path, the car at the start, and the caption.
void DrawResult(cairo_t* cr, const View& v, const Plotted& p, int height) {
  const planning::PlanResult& r = p.plan;
  if (!r.path.empty()) {
    std::vector<Vec2> path;
    for (const planning::PathPoint& q : r.path) path.push_back(q.pose.position());
    SetColour(cr, 0x0b6e2e);
    cairo_set_line_width(cr, std::max(2.0, 0.2 * v.scale));
    Polyline(cr, v, path);
    cairo_stroke(cr);
  }
  const VehicleParams vehicle;
  const double ahead = vehicle.length_m * 0.5 - (vehicle.length_m - vehicle.wheelbase_m - vehicle.front_overhang_m);
  Rectangle(cr, v, p.scenario.start, ahead, vehicle.length_m, vehicle.width_m);
  SetColour(cr, 0xd62020);
  cairo_fill(cr);

  SetColour(cr, 0x000000);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::max(10.0, height / 40.0));
  const planning::PlanTrace& trace = *r.trace;
  const std::string caption = p.scenario.name + ": hybrid " + planning::ToString(r.status) + ", " +
                              std::to_string(trace.samples.size()) + " samples, " +
                              std::to_string(trace.invalid_nodes.size()) + " invalid nodes, " +
                              std::to_string(trace.edges_checked.size()) + " edges checked";
  cairo_move_to(cr, 10.0, std::max(10.0, height / 40.0) + 6.0);
  cairo_show_text(cr, caption.c_str());
}

int PlotPlan(const PlotArgs& args) {
  const Plotted p = PlanOnce(args);
  const planning::PlanResult& r = p.plan;
  const planning::PlanTrace& trace = *r.trace;
  std::printf("%s: hybrid %s: %s; length %.2f m, %zu solutions, first after %.1f ms; %d searches, %zu samples, "
              "%zu invalid nodes, %zu edges checked\n",
              p.scenario.name.c_str(), planning::ToString(r.status), r.message.c_str(), r.length_m, r.improvements.size(),
              r.improvements.empty() ? 0.0 : 1e3 * r.improvements.front().time_s, r.iterations, trace.samples.size(),
              trace.invalid_nodes.size(), trace.edges_checked.size());
  const View v = ViewOf(p, args.width, args.height);

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, args.width, args.height), &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = context.get();
  SetColour(cr, 0xf4f4f0);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  const double px = std::max(1.0, 0.06 * v.scale);   // a line about 6 cm wide, at least a pixel
  DrawLanes(cr, v, p.map, px);
  DrawObstacles(cr, v, p.scenario.obstacles);
  DrawSearch(cr, v, trace, px);
  DrawResult(cr, v, p, args.height);

  cairo_surface_flush(surface.get());
  if (cairo_surface_write_to_png(surface.get(), args.out.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw InputError(args.out, 0, "--out", "cannot write the PNG file");
  }
  std::printf("wrote %s (%dx%d, a view of %.0f x %.0f m)\n", args.out.c_str(), args.width, args.height,
              args.width / v.scale, args.height / v.scale);
  return 0;
}

}  // namespace

void AddPlotPlanCommand(CLI::App& app, CommandFn* run) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot-plan", "draw the hybrid planner's search on a scenario (the paper's Fig. 4)");
  cmd->add_option("scenario", a->scenario, "scenario name (e.g. paper_b) or file")->required();
  cmd->add_option("--out", a->out, "PNG file to write")->required();
  cmd->add_option("--width", a->width, "picture width, px")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->add_option("--height", a->height, "picture height, px")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->add_option("--seed", a->seed, "planner seed (default: the scenario's)");
  cmd->add_option("--budget-s", a->budget_s, "planner time budget")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->callback([a, run] { *run = [a] { return PlotPlan(*a); }; });
}

}  // namespace autopath::cli
