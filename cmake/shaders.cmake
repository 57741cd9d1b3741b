# shadowlab_add_shaders(TARGET file.vert file.frag ...)
# Compiles GLSL to SPIR-V at build time and embeds it as a uint32 array in a generated header
# named after the file (gbuffer.vert -> shaders/gbuffer_vert.h, array kGbufferVertSpv), so the
# binaries need no shader files at run time. A GLSL error fails the build; glslangValidator
# prints the file and line.
function(shadowlab_add_shaders target)
    set(outDir ${CMAKE_CURRENT_BINARY_DIR}/shaders)
    file(MAKE_DIRECTORY ${outDir})
    set(headers)
    foreach(src ${ARGN})
        get_filename_component(abs ${src} ABSOLUTE)
        get_filename_component(name ${src} NAME)
        string(REPLACE "." "_" stem ${name})
        # kGbufferVertSpv from gbuffer_vert
        string(REPLACE "_" ";" parts ${stem})
        set(var "k")
        foreach(p ${parts})
            string(SUBSTRING ${p} 0 1 first)
            string(TOUPPER ${first} first)
            string(SUBSTRING ${p} 1 -1 rest)
            string(APPEND var "${first}${rest}")
        endforeach()
        string(APPEND var "Spv")
        set(out ${outDir}/${stem}.h)
        add_custom_command(
            OUTPUT ${out}
            COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}
                    -I${PROJECT_SOURCE_DIR} --quiet --vn ${var} --depfile ${out}.d -o ${out} ${abs}
            DEPENDS ${abs}
            # glslang's depfile lists every #included file, so editing a shared header
            # (framework/shadow/sampling.h) rebuilds every shader that includes it.
            DEPFILE ${out}.d
            COMMENT "GLSL ${name}"
            VERBATIM)
        list(APPEND headers ${out})
    endforeach()
    target_sources(${target} PRIVATE ${headers})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
