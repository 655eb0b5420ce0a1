# The tree's formatting: every C and C++ file git tracks is as .clang-format (Google style, 120
# columns) formats it. scripts/format.sh rewrites the files; this test runs its --check mode, which
# lists the files that differ and fails.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME Style.EveryTrackedSourceIsClangFormatted
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
