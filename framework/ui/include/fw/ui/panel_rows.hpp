// fw::ui::fillWorldRows: the panel's collider and contact rows from a fw::world::World and its
// last step (the table only copies what the world says).
#pragma once

#include "fw/debug/palette.hpp"
#include "fw/ui/debug_panel.hpp"
#include "fw/world/world.hpp"

namespace fw::ui {

/// Replaces data.colliders with one row per collider of `world` (World::colliders() order: id,
/// name, type, role, float world bounds, the number of `last`'s contacts it is in, palette.contact
/// when in one else palette.free) and data.contacts with `last`'s begin and stay contacts sorted
/// by (a, b); data.frame = world.frame(). Each row keeps the wireframe switch its id had in
/// data.colliders (new ids: on).
void fillWorldRows(PanelData& data, const world::World& world, const world::StepResult& last,
                   const debug::Palette& palette = {});

}  // namespace fw::ui
