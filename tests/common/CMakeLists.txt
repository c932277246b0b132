tweezers_add_test(NAME test_common SOURCES test_config.cpp test_cli.cpp test_json.cpp test_clock.cpp
  test_idle_poll.cpp
  DEPS tweezers::common LABELS unit)
