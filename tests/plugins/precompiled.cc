// The precompiled header's owner (CMakeLists.txt): it compiles nothing of its own.
