# rled::diagrams — wired diagrams: the pendulum demo now; the paper's RLED + ASMC
# reference diagram and its scenarios come next.
rled_add_library(diagrams
  SOURCES pendulum_demo.cc
  PUBLIC_LIBS rled::framework)
