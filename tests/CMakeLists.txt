include(Catch)
add_subdirectory(detector)
