# The seeded bugs of scripts/mutate.sh (docs/STABILITY.md, "Mutation testing"). mutants_apply
# checks, in a second, that every patch still applies to this source tree and carries the
# header mutate.sh reads, so an edit that moves the code a patch changes fails here, in CI,
# rather than in the next mutation run (10-40 min, docs/STABILITY.md).
add_test(NAME mutants_apply COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_patches.sh
                                    ${PROJECT_SOURCE_DIR})
shadowlab_test_environment(mutants_apply mutants_apply)
# 77: the sources are not a git checkout (a tarball), so there is nothing to apply against.
set_tests_properties(mutants_apply PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
