# A real one-node Slurm (slurm-wlm, munge) running contrib/slurm/annotate.sbatch.
add_test(NAME slurm_array_annotates_like_a_local_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_annotate_test.sh $<TARGET_FILE:dockring>
  ${PROJECT_SOURCE_DIR}/contrib/slurm/annotate.sbatch)
set_tests_properties(slurm_array_annotates_like_a_local_run PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
