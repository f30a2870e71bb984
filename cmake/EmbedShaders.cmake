# Embeds .glsl files into a C++ source at build time, so the binary needs no shader files at run time.
# relief_embed_shaders(TARGET target DIR shader_dir) adds the generated source to target; the generated
# table maps each file name (relative to DIR) to its text. Rebuilds when any shader changes.
set(RELIEF_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedShadersScript.cmake)

function(relief_embed_shaders)
  cmake_parse_arguments(ARG "" "TARGET;DIR" "" ${ARGN})
  file(GLOB shader_files CONFIGURE_DEPENDS ${ARG_DIR}/*.glsl)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${ARG_DIR} -DOUTPUT=${output} -P ${RELIEF_EMBED_SCRIPT}
    DEPENDS ${shader_files} ${RELIEF_EMBED_SCRIPT}
    COMMENT "Embedding shaders from ${ARG_DIR}"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE ${output})
endfunction()
