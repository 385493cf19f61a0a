# Tests of io/snapshot, io/checkpoint and the Python tools (tools/). Included from
# tests/CMakeLists.txt, so relative source paths are relative to tests/.
granhydro_add_host_tests(io_tests unit 120 granhydro_io
  io/test_snapshot.cpp
  io/test_checkpoint.cpp
  io/test_csv_log.cpp
  io/test_durable_file.cpp
)
target_include_directories(io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io)
# checkpoint_format1.h5: a checkpoint of the previous format, which this build must still read
target_compile_definitions(io_tests PRIVATE GRANHYDRO_IO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/io/data")

# Writes snapshots with analytic fields for the Python checks below.
add_executable(write_sample_snapshot io/write_sample_snapshot.cpp)
target_link_libraries(write_sample_snapshot PRIVATE granhydro_io granhydro_warnings)

# Each Python test runs the writer itself into its own fixed directory under the build tree, so
# the tests are independent and can run in parallel. Agg backend and a private matplotlib cache:
# no display and no writes to $HOME.
set(_io_py_dir ${CMAKE_CURRENT_BINARY_DIR}/io_py)
set(_io_py_env "MPLBACKEND=Agg;MPLCONFIGDIR=${_io_py_dir}/mplconfig;PYTHONDONTWRITEBYTECODE=1")
function(granhydro_io_py_test name script)
  add_test(NAME ${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/${script}
                   --writer $<TARGET_FILE:write_sample_snapshot>
                   --outdir ${_io_py_dir}/${name}
                   --tools ${PROJECT_SOURCE_DIR}/tools)
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT "${_io_py_env}")
endfunction()
granhydro_io_py_test(io.snapshot_xdmf_python test_snapshot_xdmf.py)
granhydro_io_py_test(io.side_view_python test_side_view.py)
granhydro_io_py_test(io.plot_history_python test_plot_history.py)
