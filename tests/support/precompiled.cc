// The tests' precompiled header is built with this file's target (robosim_test_pch, tests/CMakeLists.txt)
// and reused by every test binary; the file itself holds nothing.
