// fw::scene sections of the frame: "instances" (grouped by technique), "camera", "lights", "render".
#include "scene_reader.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace fw::scene::detail {

namespace {

/// world = T * Ry * Rx * Rz * S (the course's order), or "matrix" (column-major).
std::optional<glm::mat4> parseTransform(SceneReader& p, const Json& e, const std::string& path) {
  const Json* matrix = p.member(e, "matrix", path, false, "");
  const bool hasTrs = e.contains("translate") || e.contains("eulerAngles") || e.contains("scale");
  if (matrix != nullptr) {
    if (hasTrs) {
      p.problem(path, "expected either \"matrix\" or \"translate\"/\"eulerAngles\"/\"scale\", got both");
      return std::nullopt;
    }
    auto xs = p.floats(*matrix, child(path, "matrix"), 16, kCoordinate);
    if (!xs) return std::nullopt;
    const glm::mat4 m = glm::make_mat4(xs->data());
    if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f) {
      p.problem(child(path, "matrix"),
                "expected an affine matrix (column-major: elements 3, 7, 11 = 0 and 15 = 1), got " +
                    fw::json::numberText(m[0][3]) + ", " + fw::json::numberText(m[1][3]) + ", " +
                    fw::json::numberText(m[2][3]) + ", " + fw::json::numberText(m[3][3]));
      return std::nullopt;
    }
    return m;
  }
  bool ok = true;
  glm::vec3 t{0.0f}, r{0.0f}, s{1.0f};
  if (e.contains("translate")) {
    auto v = p.vec3(e, "translate", path, kCoordinate);
    ok = ok && v.has_value();
    if (v) t = *v;
  }
  if (e.contains("eulerAngles")) {
    auto v = p.vec3(e, "eulerAngles", path, kCoordinate);
    ok = ok && v.has_value();
    if (v) r = *v;
  }
  if (const Json* sc = p.member(e, "scale", path, false, "")) {
    if (sc->is_number()) {  // uniform scale
      auto v = p.number(*sc, child(path, "scale"), kCoordinate);
      ok = ok && v.has_value();
      if (v) s = glm::vec3{static_cast<float>(*v)};
    } else {
      auto v = p.vec3(e, "scale", path, kCoordinate);
      ok = ok && v.has_value();
      if (v) s = *v;
    }
  }
  if (!ok) return std::nullopt;
  glm::mat4 w = glm::translate(glm::mat4{1.0f}, t);
  w = glm::rotate(w, glm::radians(r.y), glm::vec3{0, 1, 0});
  w = glm::rotate(w, glm::radians(r.x), glm::vec3{1, 0, 0});
  w = glm::rotate(w, glm::radians(r.z), glm::vec3{0, 0, 1});
  return glm::scale(w, s);
}

}  // namespace

namespace {

/// `into` = the parsed value; a missing one (its problem already reported) clears `ok`.
template <class T, class U>
void take(const std::optional<T>& value, U& into, bool& ok) {
  if (value)
    into = *value;
  else
    ok = false;
}

/// What an instance element is checked against: the ids declared before the instances.
struct InstanceContext {
  std::vector<std::string> modelIds;        ///< every model id
  std::vector<std::string> textureIds;      ///< every texture id
  std::map<std::string, std::string> seen;  ///< instance ids claimed so far, with their paths
};

/// The element's "model" (required, a known id) and "id" (default: model#index); false on a problem.
bool parseInstanceNames(SceneReader& p, const Json& e, const std::string& path, InstanceContext& ctx, std::size_t index,
                        Instance& inst) {
  bool ok = true;
  auto model = p.string(e, "model", path, true);
  if (model) {
    inst.model = *model;
    if (std::find(ctx.modelIds.begin(), ctx.modelIds.end(), *model) == ctx.modelIds.end()) {
      p.problem(child(path, "model"),
                "unknown model id \"" + *model + "\" (known models: " + listIds(ctx.modelIds) + ")");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (e.contains("id")) {
    auto id = p.string(e, "id", path, false);
    if (id) {
      inst.id = *id;
      claimId(p, ctx.seen, *id, child(path, "id"), "instance");
    }
    ok = ok && id.has_value();
  } else if (model) {
    inst.id = *model + "#" + std::to_string(index);
  }
  return ok;
}

/// The element's "texture": one id or an array of known texture ids; false on a problem.
bool parseInstanceTextures(SceneReader& p, const Json& e, const std::string& path, const InstanceContext& ctx,
                           Instance& inst) {
  const Json* tex = p.member(e, "texture", path, false, "");
  if (tex == nullptr) return true;
  bool ok = true;
  std::vector<const Json*> names;
  if (tex->is_string())
    names.push_back(tex);
  else if (tex->is_array())
    for (const auto& t : *tex) names.push_back(&t);
  else
    p.expected(child(path, "texture"), "an array of texture ids", tex), ok = false;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string tpath = tex->is_string() ? child(path, "texture") : child(child(path, "texture"), k);
    if (!names[k]->is_string()) {
      p.expected(tpath, "a texture id (string)", names[k]);
      ok = false;
      continue;
    }
    const std::string name = names[k]->get<std::string>();
    if (std::find(ctx.textureIds.begin(), ctx.textureIds.end(), name) == ctx.textureIds.end()) {
      p.problem(tpath, "unknown texture id \"" + name + "\" (known textures: " + listIds(ctx.textureIds) + ")");
      ok = false;
    }
    inst.textures.push_back(name);
  }
  return ok;
}

/// The element's optional "color", "specular", "shininess" and "role"; false on a problem.
bool parseInstanceLook(SceneReader& p, const Json& e, const std::string& path, Instance& inst) {
  bool ok = true;
  if (e.contains("color")) take(p.vec3(e, "color", path, kNonNegative), inst.color, ok);
  if (e.contains("specular")) take(p.number(e, "specular", path, kNonNegative), inst.specular, ok);
  if (e.contains("shininess")) take(p.number(e, "shininess", path, kPositive), inst.shininess, ok);
  if (auto role = p.string(e, "role", path, false)) {
    if (auto r = parseInstanceRole(*role)) {
      inst.role = *r;
    } else {
      p.problem(child(path, "role"), "expected \"static\", \"mover\" or \"trigger\", got \"" + *role + "\"");
      ok = false;
    }
  } else if (e.contains("role")) {
    ok = false;  // not a string: reported by p.string
  }
  return ok;
}

/// The instance's collider, if its model has one, placed by its world matrix: its world bounds must
/// stay within the float range (the world and the debugger place it so); false on a problem.
bool checkPlacedCollider(SceneReader& p, const Scene& scene, const Instance& inst, const std::string& path) {
  const auto model =
      std::find_if(scene.models.begin(), scene.models.end(), [&](const Model& m) { return m.id == inst.model; });
  if (model == scene.models.end() || !model->collider) return true;
  try {
    (void)collision::worldBounds(model->collider->placed(inst.world));
    return true;
  } catch (const std::exception& e) {
    p.problem(path,
              "expected a transform that keeps the model's collider within the float range, got one that "
              "places it beyond: " +
                  std::string(e.what()));
    return false;
  }
}

}  // namespace

void parseInstances(SceneReader& p, const Json& root, Scene& scene) {
  const Json* groups = p.array(root, "instances", "", true);
  if (groups == nullptr) return;
  InstanceContext ctx;
  for (const auto& m : scene.models) ctx.modelIds.push_back(m.id);
  for (const auto& t : scene.textures) ctx.textureIds.push_back(t.id);
  forEachObject(p, groups, "/instances", "an object {\"technique\", \"elements\"}", {"technique", "elements"},
                [&](const Json& group, const std::string& gpath) {
                  Technique technique;
                  if (auto name = p.string(group, "technique", gpath, true)) technique.name = *name;
                  const Json* elements = p.array(group, "elements", gpath, true);
                  if (elements == nullptr) return;
                  forEachObject(p, elements, child(gpath, "elements"),
                                "an instance object {\"id\", \"model\", \"texture\", transform}",
                                {"id", "model", "texture", "matrix", "translate", "eulerAngles", "scale", "color",
                                 "specular", "shininess", "role"},
                                [&](const Json& e, const std::string& path) {
                                  Instance inst;
                                  // Every part is parsed (and its problems reported) even after an earlier one failed.
                                  bool ok = parseInstanceNames(
                                      p, e, path, ctx, scene.instanceCount() + technique.instances.size(), inst);
                                  ok = parseInstanceTextures(p, e, path, ctx, inst) && ok;
                                  if (auto w = parseTransform(p, e, path))
                                    inst.world = *w;
                                  else
                                    ok = false;
                                  ok = parseInstanceLook(p, e, path, inst) && ok;
                                  ok = ok && checkPlacedCollider(p, scene, inst, path);
                                  if (ok) technique.instances.push_back(std::move(inst));
                                });
                  scene.techniques.push_back(std::move(technique));
                });
}

void parseCamera(SceneReader& p, const Json& root, Scene& scene) {
  const Json* cam = p.object(root, "camera", "", false);
  if (cam == nullptr) return;
  const std::string path = "/camera";
  p.warnUnknown(*cam, path, {"position", "target", "up", "fovY", "near", "far"});
  Camera& c = scene.camera;
  bool ok = true;
  if (cam->contains("position")) take(p.vec3(*cam, "position", path, kCoordinate), c.position, ok);
  if (cam->contains("target")) take(p.vec3(*cam, "target", path, kCoordinate), c.target, ok);
  if (cam->contains("up")) take(p.vec3(*cam, "up", path, kCoordinate), c.up, ok);
  if (cam->contains("fovY")) take(p.number(*cam, "fovY", path, Range{0.0, 180.0, true, true}), c.fovYDegrees, ok);
  if (cam->contains("near")) take(p.number(*cam, "near", path, kPositive), c.nearPlane, ok);
  if (cam->contains("far")) take(p.number(*cam, "far", path, kPositive), c.farPlane, ok);
  if (!ok) return;
  const glm::vec3 d = c.target - c.position;
  if (glm::length(d) == 0.0f) {
    p.problem(child(path, "target"), "expected a target different from the camera position, got the same point");
  } else if (glm::length(c.up) == 0.0f || glm::length(glm::cross(glm::normalize(d), glm::normalize(c.up))) < 1e-6f) {
    p.problem(
        child(path, "up"),
        "expected an up vector not parallel to the view direction (target - position), got a parallel or zero one");
  }
  if (c.farPlane <= c.nearPlane) {
    p.problem(child(path, "far"), "expected far > near (" + fw::json::numberText(c.nearPlane) + "), got " +
                                      fw::json::numberText(c.farPlane));
  }
}

void parseLights(SceneReader& p, const Json& root, Scene& scene) {
  const Json* lights = p.object(root, "lights", "", false);
  if (lights == nullptr) return;
  const std::string path = "/lights";
  p.warnUnknown(*lights, path, {"ambient", "point"});
  if (lights->contains("ambient")) {
    if (auto a = p.vec3(*lights, "ambient", path, kNonNegative)) scene.lights.ambient = *a;
  }
  forEachObject(p, p.array(*lights, "point", path, false), child(path, "point"),
                "a point light {\"position\", \"color\", \"intensity\", \"radius\"}",
                {"position", "color", "intensity", "radius"}, [&](const Json& l, const std::string& lpath) {
                  PointLight light;
                  bool ok = true;
                  take(p.vec3(l, "position", lpath, kCoordinate, true), light.position, ok);
                  if (l.contains("color")) take(p.vec3(l, "color", lpath, kNonNegative), light.color, ok);
                  if (l.contains("intensity")) take(p.number(l, "intensity", lpath, kNonNegative), light.intensity, ok);
                  if (l.contains("radius")) take(p.number(l, "radius", lpath, kPositive), light.radius, ok);
                  if (ok) scene.lights.points.push_back(light);
                });
}

void parseRender(SceneReader& p, const Json& root, Scene& scene) {
  const Json* r = p.object(root, "render", "", false);
  if (r == nullptr) return;
  const std::string path = "/render";
  p.warnUnknown(*r, path, {"mode", "view", "clearColor", "width", "height"});
  RenderSettings& s = scene.render;
  auto choice = [&](std::string_view key, const std::vector<std::string>& choices, std::string& into) {
    auto v = p.string(*r, key, path, false);
    if (!v) return;
    if (std::find(choices.begin(), choices.end(), *v) == choices.end()) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
      p.problem(child(path, key), "expected one of " + list + ", got \"" + *v + "\"");
      return;
    }
    into = *v;
  };
  choice("mode", renderModeNames(), s.mode);
  choice("view", viewNames(), s.view);
  if (r->contains("clearColor")) {
    if (auto c = p.vec3(*r, "clearColor", path, kUnit)) s.clearColor = *c;
  }
  for (std::string_view key : {"width", "height"}) {
    const Json* v = p.member(*r, key, path, false, "");
    if (v == nullptr) continue;
    if (!v->is_number_integer() || v->get<std::int64_t>() < 1 || v->get<std::int64_t>() > 16384) {
      p.expected(child(path, key), "an integer in [1, 16384]", v);
      continue;
    }
    (key == "width" ? s.width : s.height) = static_cast<std::uint32_t>(v->get<std::int64_t>());
  }
}

}  // namespace fw::scene::detail
