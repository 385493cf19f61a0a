# owned by the config work: tests of io/config_file
