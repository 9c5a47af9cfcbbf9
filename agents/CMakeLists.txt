add_subdirectory(row)
