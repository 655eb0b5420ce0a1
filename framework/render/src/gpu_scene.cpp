#include "fw/render/gpu_scene.hpp"

#include <string>

#include "fw/scene/image_file.hpp"

namespace fw::render {

namespace {
bool isMirror(const glm::mat4& world) { return glm::determinant(glm::mat3(world)) < 0.0f; }
}  // namespace

GpuScene::GpuScene(const core::Context& context, const scene::Scene& scene)
    : context_(context),
      scene_(scene),
      materialLayout_(context,
                      {{kAlbedoBinding, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0}}) {
  models_.reserve(scene.models.size());
  for (const scene::Model& m : scene.models) models_.emplace_back(context, m.mesh, vertexLayout());
  textures_.reserve(scene.textures.size() + 1);
  for (const scene::Texture& t : scene.textures) {
    const scene::DecodedImage image = scene::decodeImage(t.file);
    if (!image.failure.empty()) {
      throw Error("cannot load texture '" + t.file.string() + "': " + image.failure +
                  " (is the path right, relative to the scene file, and is it a PNG/JPEG/TGA/BMP?)");
    }
    textures_.push_back(gpu::Texture::fromPixels(context, image.width, image.height, image.rgba,
                                                 t.srgb ? gpu::TextureKind::Color : gpu::TextureKind::Data));
  }
  textures_.push_back(gpu::Texture::white(context));
  materialSets_.reserve(textures_.size());
  for (const gpu::Texture& t : textures_) {
    materialSets_.emplace_back(context, materialLayout_, 1);
    materialSets_.back().setImage(kAlbedoBinding, t.image().view(), t.sampler());
  }

  // Indices through the scene's own lookups (which name an unknown id in their error).
  const std::size_t white = textures_.size() - 1;
  for (const scene::Technique& technique : scene.techniques) {
    for (const scene::Instance& inst : technique.instances) {
      GpuInstance g;
      g.model = static_cast<std::size_t>(&scene.model(inst.model) - scene.models.data());
      g.material = inst.textures.empty()
                       ? white
                       : static_cast<std::size_t>(&scene.texture(inst.textures.front()) - scene.textures.data());
      g.world = inst.world;
      g.mirrored = isMirror(inst.world);
      g.color = inst.color;
      g.specular = inst.specular;
      g.shininess = inst.shininess;
      instances_.push_back(g);
      instanceIds_.emplace_back(inst.id);
    }
  }
  bounds_ = scene::sceneBounds(scene);
}

std::size_t GpuScene::instanceIndex(std::string_view id) const {
  for (std::size_t i = 0; i < instanceIds_.size(); ++i) {
    if (instanceIds_[i] == id) return i;
  }
  throw Error("GpuScene: no instance has the id '" + std::string(id) + "' (scene " + scene_.file.string() + ")");
}

void GpuScene::setWorld(std::size_t index, const glm::mat4& world) {
  if (index >= instances_.size()) {
    throw Error("GpuScene::setWorld: instance " + std::to_string(index) + " does not exist (the scene has " +
                std::to_string(instances_.size()) + ")");
  }
  instances_[index].world = world;
  instances_[index].mirrored = isMirror(world);
}

gpu::PipelineDesc GpuScene::pipelineDesc(const char* vertexShader, const char* fragmentShader,
                                         const gpu::DescriptorSetLayout& frameLayout, VkFrontFace front,
                                         std::uint32_t subpass) const {
  gpu::PipelineDesc d;
  d.vertexShader = vertexShader;
  d.fragmentShader = fragmentShader;
  d.vertex = vertexLayout();
  d.setLayouts = {frameLayout.handle(), materialLayout_.handle()};
  d.pushConstantSize = sizeof(InstancePush);
  d.frontFace = front;
  d.subpass = subpass;
  return d;
}

void GpuScene::draw(VkCommandBuffer cmd, const gpu::Pipeline& pipeline, const gpu::Pipeline& mirroredPipeline,
                    std::uint32_t materialSet, std::uint32_t view) const {
  pipeline.bind(cmd);
  std::size_t boundMaterial = SIZE_MAX;
  bool boundMirrored = false;
  for (const GpuInstance& inst : instances_) {
    if (inst.mirrored != boundMirrored) {
      // Both pipelines share one layout, so the bound descriptor sets stay valid.
      (inst.mirrored ? mirroredPipeline : pipeline).bind(cmd);
      boundMirrored = inst.mirrored;
    }
    if (inst.material != boundMaterial) {
      materialSets_.at(inst.material).bind(cmd, pipeline.layout(), materialSet, 0);
      boundMaterial = inst.material;
    }
    InstancePush push;
    push.model = inst.world;
    push.colorSpecular = glm::vec4(inst.color, inst.specular);
    push.shininess = inst.shininess;
    push.view = view;
    pipeline.push(cmd, &push, sizeof push);
    models_.at(inst.model).draw(cmd);
  }
}

}  // namespace fw::render
