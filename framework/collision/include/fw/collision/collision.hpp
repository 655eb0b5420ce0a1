// fw::collision, everything: shapes, Collider + collidesWith, pair tests, fitting.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/capsule.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/fit.hpp"
#include "fw/collision/obb.hpp"
#include "fw/collision/pair_tests.hpp"
#include "fw/collision/point.hpp"
#include "fw/collision/sphere.hpp"
