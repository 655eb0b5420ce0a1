#include "fw/ui/debugger_panel.hpp"

#include <algorithm>

#include "fw/debug/tree_lines.hpp"
#include "fw/ui/panel_rows.hpp"

namespace fw::ui {

namespace {

/// The deepest node depth of the tree the panel's BVH switch shows (0 for an empty tree).
int deepestDepth(const world::World& world) {
  const std::vector<int> depths = debug::nodeDepths(world.treeNodes(false));
  return depths.empty() ? 0 : *std::max_element(depths.begin(), depths.end());
}

}  // namespace

DebuggerPanel::DebuggerPanel(const core::Context& context, const debug::Debugger& debugger,
                             const ImGuiLayerOptions& options)
    : layer_(context, debugger.overlayPass(), options) {}

PanelRequests DebuggerPanel::update(const world::World& world, const world::StepResult& last,
                                    debug::Debugger& debugger) {
  fillWorldRows(data_, world, last);
  data_.depthMode = debugger.depthMode();
  data_.treeShown = debugger.tree() != debug::TreeShown::None;
  data_.treeDeepest = deepestDepth(world);
  data_.treeDepths = debugger.treeDepths();
  data_.treeDepths.max = std::min(data_.treeDepths.max, data_.treeDeepest);

  layer_.newFrame();
  const PanelRequests asked = panel_.draw(data_);

  if (asked.depthMode) debugger.setDepthMode(*asked.depthMode);
  if (asked.treeShown || asked.treeDepths) {
    const bool shown = asked.treeShown.value_or(data_.treeShown);
    debugger.setTree(shown ? debug::TreeShown::Others : debug::TreeShown::None,
                     asked.treeDepths.value_or(data_.treeDepths));
  }
  for (const WireframeRequest& w : asked.wireframes) {
    debugger.setColliderVisible(w.id, w.shown);
    for (ColliderRow& row : data_.colliders) {
      if (row.id == w.id) row.wireframe = w.shown;
    }
  }
  return asked;
}

}  // namespace fw::ui
