// Why a plan failed, in words a user with a real map can act on (issue 13, item 2), for the lattice and
// the hybrid planner alike: the start not joined to the graph (and the nearest lattice node), the
// destination not reachable in the lane graph from the start with the obstacles aside, or the way
// blocked (and by which obstacles). A start part way along an edge into the destination (a car that
// stopped on a blocked park manoeuvre) is the way blocked, not the destination unreachable (issue 16).
#pragma once

#include <string>
#include <vector>

#include "common/obstacle.h"
#include "map/map_index.h"
#include "planning/lattice_graph.h"
#include "planning/reverse_tree.h"

namespace autopath::planning {

// "the nearest lattice node is N (lane L) at (x, y), D m away, heading H rad off the start's".
std::string NearestNodeNote(const LatticeGraph& graph, const map::MapIndex& index, const Pose2& start);

// Whether a destination node of `tree` can be reached from any of `from` over every edge of `graph`,
// enabled or not (the obstacles aside: a planner disables edges it finds in collision). Breadth-first.
bool ReachesDestination(const LatticeGraph& graph, const ReverseTree& tree, const std::vector<int>& from);

// Whether `start` lies part way along an edge of `graph` (within 0.5 m of one of its poses, the heading
// within 0.3 rad) whose head reaches a destination node of `tree`: a car that stopped on its way in (the
// edge blocked further on) is past the nodes a plan can join, yet the lane graph does lead it there.
bool OnEdgeToDestination(const LatticeGraph& graph, const ReverseTree& tree, const Pose2& start);

// With the destination not reachable from the nodes a plan joined but the start on an edge into it
// (OnEdgeToDestination): "the start lies part way along ... the way in was " + BlockedNote; else "".
std::string OnEdgeNote(const LatticeGraph& graph, const ReverseTree& tree, const Pose2& start,
                       const std::vector<Obstacle>& obstacles, const std::vector<int>& blockers);

// "blocked by ID, ID (N edges in collision in this plan)": the ids of `obstacles` named by `blockers`
// (one per edge the plan found in collision, its obstacle's index, -1 when the search did not say), in
// the order first met; "blocked" alone when none is named; blocked by earlier plans' edges when the
// plan found none.
std::string BlockedNote(const std::vector<Obstacle>& obstacles, const std::vector<int>& blockers);

}  // namespace autopath::planning
