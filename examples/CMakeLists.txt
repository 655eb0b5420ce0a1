# Examples: every subfolder with a CMakeLists.txt (plugins/: collider plug-ins for `testbed collide
# --impl plugin:PATH.so`, built against include/testbed/collider_plugin.h alone).
fw_add_subfolders()
