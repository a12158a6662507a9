
add_subdirectory(reports)
