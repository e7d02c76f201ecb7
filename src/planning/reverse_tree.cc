#include "planning/reverse_tree.h"

#include <algorithm>

namespace autopath::planning {

ReverseTree::ReverseTree(const LatticeGraph& graph) : graph_(&graph) {
  const std::size_t n = static_cast<std::size_t>(graph.num_nodes());
  g_.assign(n, kInfinity);
  rhs_.assign(n, kInfinity);
  terminal_.assign(n, kInfinity);
  next_.assign(n, -1);
}

void ReverseTree::SetDestination(const std::vector<std::pair<int, double>>& destination) {
  const std::size_t n = static_cast<std::size_t>(graph_->num_nodes());
  g_.assign(n, kInfinity);
  rhs_.assign(n, kInfinity);
  terminal_.assign(n, kInfinity);
  next_.assign(n, -1);
  queue_ = {};
  for (const auto& [node, cost] : destination) terminal_[node] = std::min(terminal_[node], cost);
  for (const auto& [node, cost] : destination) {
    rhs_[node] = terminal_[node];
    queue_.push({rhs_[node], node});
  }
  Settle();
}

void ReverseTree::OnEdgeDisabled(int edge) {
  UpdateNode(graph_->edge(edge).from);
  Settle();
}

void ReverseTree::OnEdgesDisabled(const std::vector<int>& edges) {
  for (int e : edges) UpdateNode(graph_->edge(e).from);
  Settle();
}

void ReverseTree::OnEdgeAdded(int edge) {
  UpdateNode(graph_->edge(edge).from);
  Settle();
}

void ReverseTree::OnNodeAdded(int node) {
  const std::size_t n = static_cast<std::size_t>(graph_->num_nodes());
  g_.resize(n, kInfinity);
  rhs_.resize(n, kInfinity);
  terminal_.resize(n, kInfinity);
  next_.resize(n, -1);
  UpdateNode(node);
  Settle();
}

// Recomputes rhs (and the best out-edge) of `node` and queues it if it is inconsistent.
void ReverseTree::UpdateNode(int node) {
  double best = terminal_[node];
  int best_edge = -1;
  for (int e : graph_->out_edges(node)) {
    const LatticeEdge& edge = graph_->edge(e);
    if (!edge.enabled) continue;
    const double c = edge.cost + g_[edge.to];
    if (c < best) {
      best = c;
      best_edge = e;
    }
  }
  rhs_[node] = best;
  next_[node] = best_edge;
  if (g_[node] != rhs_[node]) queue_.push({Key(node), node});
}

void ReverseTree::Settle() {
  settled_last_ = 0;
  while (!queue_.empty()) {
    const auto [key, u] = queue_.top();
    queue_.pop();
    if (g_[u] == rhs_[u] || key != Key(u)) continue;   // stale entry
    ++settled_last_;
    if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];   // over-consistent: lower it, as Dijkstra does
    } else {
      g_[u] = kInfinity;   // under-consistent: raise it, then re-derive it from its out-edges
      UpdateNode(u);
    }
    for (int e : graph_->in_edges(u)) {
      if (graph_->edge(e).enabled) UpdateNode(graph_->edge(e).from);
    }
  }
}

}  // namespace autopath::planning
