# The flight build's worst-case stack check (tools/stack): the tool is built for the host as a
# project of its own, since this build cross-compiles.
include(ExternalProject)
set(ROVERNAV_STACK_TOOL_DIR ${CMAKE_BINARY_DIR}/host-tools/stack)
set(ROVERNAV_STACK_TOOL ${ROVERNAV_STACK_TOOL_DIR}/rovernav-stack)
ExternalProject_Add(rovernav_stack_tool
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/tools/stack
  BINARY_DIR ${ROVERNAV_STACK_TOOL_DIR}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${ROVERNAV_STACK_TOOL_DIR} --target rovernav-stack
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${ROVERNAV_STACK_TOOL})

# The static libraries <target> links, directly or through others (by target name).
function(rovernav_linked_libraries target out)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue t)
    if(NOT TARGET ${t} OR t IN_LIST seen)
      continue()
    endif()
    get_target_property(imported ${t} IMPORTED)
    if(imported)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    set(deps "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(deps ${t} LINK_LIBRARIES)
    endif()
    get_target_property(interface_deps ${t} INTERFACE_LINK_LIBRARIES)
    foreach(d IN LISTS deps interface_deps)
      # Private deps of a static library show as $<LINK_ONLY:...>; "::@" marks directory scopes.
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" d "${d}")
      if(d AND NOT d MATCHES "-NOTFOUND$" AND NOT d MATCHES "^::@")
        list(APPEND queue ${d})
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# rovernav_stack_check(<executable> CONFIGS <files...>): after <executable> links, the tool
# bounds each context's stack from the call graphs of every object linked into it and fails the
# build above a budget; the report goes to <executable>.stack.txt beside the image.
function(rovernav_stack_check target)
  cmake_parse_arguments(ARG "" "" "CONFIGS" ${ARGN})
  rovernav_linked_libraries(${target} linked)
  set(objects "")
  foreach(t IN LISTS linked)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE" OR type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY")
      list(APPEND objects "$<TARGET_OBJECTS:${t}>")
    endif()
  endforeach()
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/${target}.objects.txt)
  file(GENERATE OUTPUT ${list_file} CONTENT "$<JOIN:${objects},\n>\n")
  set(report ${CMAKE_CURRENT_BINARY_DIR}/${target}.stack.txt)
  set(config_args "")
  foreach(c IN LISTS ARG_CONFIGS)
    list(APPEND config_args --config ${c})
  endforeach()
  add_custom_command(OUTPUT ${report}
    COMMAND ${ROVERNAV_STACK_TOOL} ${config_args} --objects ${list_file}
            --elf $<TARGET_FILE:${target}> --report ${report}
    DEPENDS ${target} $<TARGET_FILE:${target}> ${ARG_CONFIGS} ${list_file} rovernav_stack_tool
            ${ROVERNAV_STACK_TOOL}
    COMMENT "Worst-case stack of each context of ${target}"
    VERBATIM)
  add_custom_target(${target}_stack ALL DEPENDS ${report})
  set_target_properties(${target} PROPERTIES ROVERNAV_STACK_REPORT ${report})
endfunction()
