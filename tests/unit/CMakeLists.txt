add_subdirectory(libbirp)
