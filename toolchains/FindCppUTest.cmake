# Finds CppUTest as Debian installs it (libcpputest-dev). Debian bookworm's own
# CppUTestConfig.cmake computes its prefix one level too high (/usr/lib/include, /usr/lib/lib)
# and cannot be used, so find_package(CppUTest MODULE) lands here.
# Defines CppUTest::CppUTest and CppUTest::CppUTestExt.
find_path(CppUTest_INCLUDE_DIR CppUTest/TestHarness.h)
find_library(CppUTest_LIBRARY NAMES CppUTest)
find_library(CppUTest_EXT_LIBRARY NAMES CppUTestExt)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CppUTest
  REQUIRED_VARS CppUTest_LIBRARY CppUTest_EXT_LIBRARY CppUTest_INCLUDE_DIR)
if(CppUTest_FOUND AND NOT TARGET CppUTest::CppUTest)
  add_library(CppUTest::CppUTest STATIC IMPORTED)
  set_target_properties(CppUTest::CppUTest PROPERTIES
    IMPORTED_LOCATION ${CppUTest_LIBRARY}
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${CppUTest_INCLUDE_DIR})
  add_library(CppUTest::CppUTestExt STATIC IMPORTED)
  set_target_properties(CppUTest::CppUTestExt PROPERTIES
    IMPORTED_LOCATION ${CppUTest_EXT_LIBRARY}
    INTERFACE_LINK_LIBRARIES CppUTest::CppUTest)
endif()
mark_as_advanced(CppUTest_INCLUDE_DIR CppUTest_LIBRARY CppUTest_EXT_LIBRARY)
