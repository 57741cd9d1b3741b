# shadowlab_source_hash(TARGET target HEADER path/name.h NAMESPACE ns VARIABLE kName
#                       SOURCES file ...)
# Generates <binary dir>/<HEADER>, which defines `inline constexpr char ns::<VARIABLE>[]`: 16 hex
# digits of a SHA-256 over the listed files (their paths relative to the project, so every
# checkout of the same sources agrees, and their bytes). A build step regenerates it whenever
# one of them changes (DEPENDS), so an edit changes the value at the next build without
# re-running CMake by hand. The header is added to `target`, whose sources include it as
# "<HEADER>".
function(shadowlab_source_hash)
    cmake_parse_arguments(arg "" "TARGET;HEADER;NAMESPACE;VARIABLE" "SOURCES" ${ARGN})
    if(NOT arg_TARGET OR NOT arg_HEADER OR NOT arg_NAMESPACE OR NOT arg_VARIABLE OR NOT arg_SOURCES)
        message(FATAL_ERROR
                "shadowlab_source_hash needs TARGET, HEADER, NAMESPACE, VARIABLE and SOURCES")
    endif()
    set(header ${CMAKE_CURRENT_BINARY_DIR}/${arg_HEADER})
    set(relative "")
    foreach(src ${arg_SOURCES})
        file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${src})
        list(APPEND relative ${rel})
    endforeach()
    add_custom_command(
        OUTPUT ${header}
        COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DHEADER=${header}
                -DNAMESPACE=${arg_NAMESPACE} -DVARIABLE=${arg_VARIABLE} -P ${PROJECT_SOURCE_DIR}/cmake/write_source_hash.cmake
                -- ${relative}
        DEPENDS ${arg_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/write_source_hash.cmake
        COMMENT "Hashing the sources of ${arg_VARIABLE}"
        VERBATIM)
    target_sources(${arg_TARGET} PRIVATE ${header})
    target_include_directories(${arg_TARGET} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
