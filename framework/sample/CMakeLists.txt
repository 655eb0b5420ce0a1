# fw::sample — what the samples in examples/ share besides BaseProject, so each one's main.cpp stays
# a lesson: the one main() (flags of docs/samples.md, --out PNG, the benchmark report, exit codes) and
# the catalogue `testbed samples` lists.
if(TARGET fw_render)
  fw_add_module(sample
    SOURCES src/sample_main.cpp src/catalog.cpp
    PUBLIC_DEPS fw_core fw_render
    PRIVATE_DEPS fw_scene fw_base)
endif()
