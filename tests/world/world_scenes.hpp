// Scenes for the world tests, built in code: one model per collider, one instance each.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/scene/scene.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace world_test {

/// One instance of a model whose collider is `local`.
struct Item {
  fw::collision::Collider local;  ///< the model's collider, in model space
  glm::mat4 world{1.0f};          ///< the instance's world matrix
  fw::scene::InstanceRole role = fw::scene::InstanceRole::Static;
};

/// A scene of one technique holding one instance "i<k>" of a model "m<k>" per item.
inline fw::scene::Scene makeScene(const std::vector<Item>& items) {
  fw::scene::Scene scene;
  fw::scene::Technique technique;
  technique.name = "t";
  for (std::size_t k = 0; k < items.size(); ++k) {
    fw::scene::Model model;
    model.id = std::string("m").append(std::to_string(k));
    model.collider = fw::scene::ModelCollider{items[k].local};
    scene.models.push_back(std::move(model));
    fw::scene::Instance instance;
    instance.id = std::string("i").append(std::to_string(k));
    instance.model = std::string("m").append(std::to_string(k));
    instance.world = items[k].world;
    instance.role = items[k].role;
    technique.instances.push_back(std::move(instance));
  }
  scene.techniques.push_back(std::move(technique));
  return scene;
}

}  // namespace world_test
