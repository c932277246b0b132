tweezers_add_test(NAME test_topic_stats SOURCES test_topic_stats.cpp DEPS tweezers::topic
  LABELS unit)
