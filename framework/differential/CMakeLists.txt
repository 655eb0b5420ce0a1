# fw::differential: running several collision implementations side by side. The one interface that
# puts the framework's own pair tests (robust, legacy) and plug-ins behind one face
# (Implementation), what an implementation answers for a case (Answer, Outcome: a verdict or a
# failure), and the shrinker that reduces a failing case to a minimal one. No oracle here: the
# testbed and the tests pass the still-fails check in (the library never depends on oracle/);
# fw::plugin builds on it.
fw_add_module(differential
  SOURCES src/implementation.cpp src/shrink.cpp
  PUBLIC_DEPS fw_collision fw_cases)
