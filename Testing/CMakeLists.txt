include(GoogleTest)
add_subdirectory(Core)
add_subdirectory(Filters)
