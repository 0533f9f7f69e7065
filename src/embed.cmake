# adam_embed_text(<target> <output.cpp> <header> <namespace::function> <files...>)
# Adds to <target> a generated source with the files' text (see embed_text.cmake); it is
# regenerated when any of the files changes.
function(adam_embed_text target output header function)
  set(files ${ARGN})
  list(JOIN files "|" joined)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DHEADER=${header} -DFUNCTION=${function}
            "-DFILES=${joined}" -P ${PROJECT_SOURCE_DIR}/src/embed_text.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/src/embed_text.cmake
    COMMENT "Embedding ${function}"
    VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()
