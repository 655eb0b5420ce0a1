#include "fw/gpu/pipeline.hpp"

#include "fw/gpu/shader_dir.hpp"

namespace fw::gpu {

namespace {
core::DeviceHandle<VkShaderModule> loadShader(const core::Context& context, const std::filesystem::path& name) {
  const std::vector<std::uint32_t> code = readSpirv(shaderPath(name));
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = code.size() * sizeof(std::uint32_t);
  info.pCode = code.data();
  VkShaderModule module = VK_NULL_HANDLE;
  core::check(vkCreateShaderModule(context.device(), &info, nullptr, &module), "vkCreateShaderModule");
  return {context.device(), module, vkDestroyShaderModule};
}

core::DeviceHandle<VkPipelineLayout> createLayout(const core::Context& context,
                                                  const std::vector<VkDescriptorSetLayout>& setLayouts,
                                                  const VkPushConstantRange* range) {
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = static_cast<std::uint32_t>(setLayouts.size());
  layoutInfo.pSetLayouts = setLayouts.data();
  layoutInfo.pushConstantRangeCount = range != nullptr ? 1 : 0;
  layoutInfo.pPushConstantRanges = range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  core::check(vkCreatePipelineLayout(context.device(), &layoutInfo, nullptr, &layout), "vkCreatePipelineLayout");
  return {context.device(), layout, vkDestroyPipelineLayout};
}

/// The one pipeline `create` (vkCreateGraphicsPipelines or vkCreateComputePipelines) makes from
/// `info`, owned; `what` names the call in the error.
template <class Create, class Info>
core::DeviceHandle<VkPipeline> createPipeline(const core::Context& context, Create create, const Info& info,
                                              const char* what) {
  VkPipeline pipeline = VK_NULL_HANDLE;
  core::check(create(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline), what);
  return {context.device(), pipeline, vkDestroyPipeline};
}

/// The stage `stage` running `module`'s "main".
VkPipelineShaderStageCreateInfo shaderStage(VkShaderStageFlagBits stage, VkShaderModule module) {
  return {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, stage, module, "main", nullptr};
}

/// The blend state of every colour attachment: every channel written, replacing the target, or
/// blended as rgb = srcColor * src + dstColor * dst and alpha = srcAlpha * src + dstAlpha * dst:
/// straight alpha blending (desc.alphaBlend) or a sum (desc.additiveBlend).
VkPipelineColorBlendAttachmentState blendState(const PipelineDesc& desc) {
  constexpr VkColorComponentFlags kRgba =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  constexpr auto blending = [](VkBlendFactor srcColor, VkBlendFactor dstColor, VkBlendFactor srcAlpha,
                               VkBlendFactor dstAlpha) {
    return VkPipelineColorBlendAttachmentState{VK_TRUE,  srcColor, dstColor,        VK_BLEND_OP_ADD,
                                               srcAlpha, dstAlpha, VK_BLEND_OP_ADD, kRgba};
  };
  return desc.alphaBlend ? blending(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA, VK_BLEND_FACTOR_ONE,
                                    VK_BLEND_FACTOR_ZERO)
         : desc.additiveBlend
             ? blending(VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE)
             : VkPipelineColorBlendAttachmentState{.colorWriteMask = kRgba};
}
}  // namespace

Pipeline::Pipeline(const core::Context& context, const RenderPass& renderPass, const PipelineDesc& desc)
    : pushStages_(desc.pushConstantStages), colorAttachments_(renderPass.colorAttachmentCount(desc.subpass)) {
  const VkPushConstantRange range{desc.pushConstantStages, 0, desc.pushConstantSize};
  layout_ = createLayout(context, desc.setLayouts, desc.pushConstantSize > 0 ? &range : nullptr);

  const core::DeviceHandle<VkShaderModule> vert = loadShader(context, desc.vertexShader);
  const core::DeviceHandle<VkShaderModule> frag = loadShader(context, desc.fragmentShader);
  const VkPipelineShaderStageCreateInfo stages[2] = {shaderStage(VK_SHADER_STAGE_VERTEX_BIT, vert.get()),
                                                     shaderStage(VK_SHADER_STAGE_FRAGMENT_BIT, frag.get())};

  const VkVertexInputBindingDescription binding = desc.vertex.binding();
  const std::vector<VkVertexInputAttributeDescription> attributes = desc.vertex.attributes();
  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  if (!desc.vertex.empty()) {
    vertexInput.vertexBindingDescriptionCount = 1;
    vertexInput.pVertexBindingDescriptions = &binding;
    vertexInput.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes.size());
    vertexInput.pVertexAttributeDescriptions = attributes.data();
  }

  VkPipelineInputAssemblyStateCreateInfo inputAssembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  inputAssembly.topology =
      desc.topology == Topology::Lines ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cullMode;
  raster.frontFace = desc.frontFace;
  raster.lineWidth = desc.lineWidth;
  raster.depthClampEnable = desc.depthClamp ? VK_TRUE : VK_FALSE;

  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = desc.depthCompare;

  // One blend state per colour attachment of the subpass (MRT), all the same.
  const std::vector<VkPipelineColorBlendAttachmentState> blends(colorAttachments_, blendState(desc));
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = colorAttachments_;
  blend.pAttachments = blends.data();

  const VkDynamicState dynamicStates[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamicStates;

  const bool hasDepth = renderPass.desc().subpasses.at(desc.subpass).depth.has_value();
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &inputAssembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = hasDepth ? &depth : nullptr;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout_.get();
  info.renderPass = renderPass.handle();
  info.subpass = desc.subpass;
  pipeline_ = createPipeline(context, vkCreateGraphicsPipelines, info, "vkCreateGraphicsPipelines");
}

void Pipeline::push(VkCommandBuffer cmd, const void* data, std::uint32_t size) const {
  vkCmdPushConstants(cmd, layout_.get(), pushStages_, 0, size, data);
}

ComputePipeline::ComputePipeline(const core::Context& context, const std::filesystem::path& shader,
                                 const std::vector<VkDescriptorSetLayout>& setLayouts, std::uint32_t pushConstantSize) {
  const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantSize};
  layout_ = createLayout(context, setLayouts, pushConstantSize > 0 ? &range : nullptr);
  const core::DeviceHandle<VkShaderModule> module = loadShader(context, shader);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = shaderStage(VK_SHADER_STAGE_COMPUTE_BIT, module.get());
  info.layout = layout_.get();
  pipeline_ = createPipeline(context, vkCreateComputePipelines, info, "vkCreateComputePipelines");
}

void ComputePipeline::push(VkCommandBuffer cmd, const void* data, std::uint32_t size) const {
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, size, data);
}

}  // namespace fw::gpu
