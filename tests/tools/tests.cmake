# The GPU check's own pieces (scripts/gpu-check.sh, tools/bench_table.py), label `scripts`: the
# table tool on small benchmark JSON samples, and the script's syntax (bash -n, and shellcheck
# where it is installed). Included from tests/CMakeLists.txt.
add_test(NAME scripts.bench_table_on_samples
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_bench_table.py ${PROJECT_SOURCE_DIR}/tools
                 ${CMAKE_CURRENT_BINARY_DIR}/bench_table)
set_tests_properties(scripts.bench_table_on_samples PROPERTIES LABELS scripts TIMEOUT 60
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
add_test(NAME scripts.gpu_check_bash_syntax COMMAND bash -n ${PROJECT_SOURCE_DIR}/scripts/gpu-check.sh)
set_tests_properties(scripts.gpu_check_bash_syntax PROPERTIES LABELS scripts TIMEOUT 30)
find_program(GRANHYDRO_SHELLCHECK shellcheck)
if(GRANHYDRO_SHELLCHECK)
  add_test(NAME scripts.gpu_check_shellcheck COMMAND ${GRANHYDRO_SHELLCHECK} -x ${PROJECT_SOURCE_DIR}/scripts/gpu-check.sh)
  set_tests_properties(scripts.gpu_check_shellcheck PROPERTIES LABELS scripts TIMEOUT 60)
endif()
# The CI format check (scripts/format.sh --check) can fail: a misformatted file is caught.
add_test(NAME scripts.format_check_catches_a_misformatted_file
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.format_check_catches_a_misformatted_file PROPERTIES LABELS scripts TIMEOUT 60)
