tweezers_add_test(NAME test_hw_codec SOURCES test_codec.cpp DEPS tweezers::hw_protocol LABELS unit)
tweezers_add_test(NAME test_hw_safety SOURCES test_supervisor.cpp DEPS tweezers::hw_safety LABELS unit)
