# Tests of analysis/ (the sweep's pattern measures) on synthetic fields. Host code alone.
granhydro_add_host_tests(analysis_tests unit 60 granhydro_analysis analysis/test_column_pattern.cpp)
