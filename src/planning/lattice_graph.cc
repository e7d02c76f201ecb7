#include "planning/lattice_graph.h"

#include <stdexcept>
#include <utility>

namespace autopath::planning {

int LatticeGraph::AddNode(const LatticeNode& node) {
  nodes_.push_back(node);
  out_.emplace_back();
  in_.emplace_back();
  return num_nodes() - 1;
}

int LatticeGraph::AddEdge(LatticeEdge edge) {
  if (edge.from < 0 || edge.from >= num_nodes() || edge.to < 0 || edge.to >= num_nodes()) {
    throw std::out_of_range("LatticeGraph::AddEdge: end node out of range");
  }
  const int id = num_edges();
  out_[edge.from].push_back(id);
  in_[edge.to].push_back(id);
  edges_.push_back(std::move(edge));
  return id;
}

}  // namespace autopath::planning
