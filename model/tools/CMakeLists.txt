tweezers_add_executable(NAME tweezers-model SOURCES model_main.cpp DEPS tweezers::model)
tweezers_add_executable(NAME tweezers-finger SOURCES finger_main.cpp DEPS tweezers::model)
