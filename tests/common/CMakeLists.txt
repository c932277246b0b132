tweezers_add_test(NAME test_common SOURCES test_config.cpp test_cli.cpp test_json.cpp
  DEPS tweezers::common LABELS unit)
