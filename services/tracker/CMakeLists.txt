# The DDS-free algorithm library: plain images in, plain features out.
tweezers_add_library(NAME tracker
  SOURCES config.cpp acquisition.cpp fit.cpp target.cpp tip.cpp tracker.cpp
  PUBLIC_DEPS tweezers::common)
