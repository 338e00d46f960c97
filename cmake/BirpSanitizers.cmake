# Sanitizers apply to the whole build (third-party code included) so that reports have full stacks.
if(BIRP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
