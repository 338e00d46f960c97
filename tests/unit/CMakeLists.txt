add_subdirectory(libbirp)
if(BIRP_HOSTED)
  add_subdirectory(offline)
endif()
