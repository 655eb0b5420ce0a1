# Each tests/<area>/ folder has its own CMakeLists.txt with its GoogleTest executables.
include(GoogleTest)
fw_add_subfolders()
