# The C++ name of a compiled shader: kGbufferVertSpv from gbuffer_vert.
function(shadowlab_spirv_variable out stem)
    string(REPLACE "_" ";" parts ${stem})
    set(var "k")
    foreach(p ${parts})
        string(SUBSTRING ${p} 0 1 first)
        string(TOUPPER ${first} first)
        string(SUBSTRING ${p} 1 -1 rest)
        string(APPEND var "${first}${rest}")
    endforeach()
    set(${out} "${var}Spv" PARENT_SCOPE)
endfunction()

# One GLSL file to shaders/<out>.h holding the SPIR-V as the uint32 array <var>, added to
# target's sources; ARGN: extra glslangValidator flags (defines).
function(shadowlab_compile_shader target abs out var comment)
    set(outDir ${CMAKE_CURRENT_BINARY_DIR}/shaders)
    file(MAKE_DIRECTORY ${outDir})
    set(header ${outDir}/${out}.h)
    add_custom_command(
        OUTPUT ${header}
        COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}
                -I${PROJECT_SOURCE_DIR} ${ARGN} --quiet --vn ${var} --depfile ${header}.d
                -o ${header} ${abs}
        DEPENDS ${abs}
        # glslang's depfile lists every #included file, so editing a shared header
        # (framework/shadow/sampling.h) rebuilds every shader that includes it.
        DEPFILE ${header}.d
        COMMENT "GLSL ${comment}"
        VERBATIM)
    target_sources(${target} PRIVATE ${header})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# shadowlab_add_shaders(TARGET file.vert file.frag ...)
# Compiles GLSL to SPIR-V at build time and embeds it as a uint32 array in a generated header
# named after the file (gbuffer.vert -> shaders/gbuffer_vert.h, array kGbufferVertSpv), so the
# binaries need no shader files at run time. A GLSL error fails the build; glslangValidator
# prints the file and line.
function(shadowlab_add_shaders target)
    foreach(src ${ARGN})
        get_filename_component(abs ${src} ABSOLUTE)
        get_filename_component(name ${src} NAME)
        string(REPLACE "." "_" stem ${name})
        shadowlab_spirv_variable(var ${stem})
        shadowlab_compile_shader(${target} ${abs} ${stem} ${var} ${name})
    endforeach()
endfunction()

# One shader compiled once per variant with a preprocessor define: for each `name=VALUE` after
# the source, shaders/<stem>_<name>.h holds k<Stem><Name>Spv compiled with -D<define>=VALUE.
# For per-variant code that a uniform branch cannot replace on lavapipe, whose per-invocation
# cost grows with the shader's size even where the branch skips the code (the shadow-map apply
# pass: 92 -> 41 ms at 1080p with one filter's code instead of five).
function(shadowlab_add_shader_variants target src define)
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" stem ${name})
    foreach(variant ${ARGN})
        string(REPLACE "=" ";" kv ${variant})
        list(GET kv 0 vname)
        list(GET kv 1 value)
        shadowlab_spirv_variable(var "${stem}_${vname}")
        shadowlab_compile_shader(${target} ${abs} ${stem}_${vname} ${var} "${name} (${vname})"
                                 -D${define}=${value})
    endforeach()
endfunction()

# One variant of a shader with any number of defines: shadowlab_add_shader_variant(TARGET src
# NAME DEF=VALUE ...) writes shaders/<stem>_<name>.h holding k<Stem><Name>Spv.
function(shadowlab_add_shader_variant target src vname)
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" stem ${name})
    set(flags "")
    foreach(d ${ARGN})
        list(APPEND flags -D${d})
    endforeach()
    shadowlab_spirv_variable(var "${stem}_${vname}")
    shadowlab_compile_shader(${target} ${abs} ${stem}_${vname} ${var} "${name} (${vname})" ${flags})
endfunction()
