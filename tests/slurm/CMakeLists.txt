# A real single-node Slurm on loopback (munged, slurmctld, slurmd started and stopped by the script) runs a
# 2-task array of shards through scripts/slurm/ and its dependent merge; the merge must equal the unsharded
# run byte for byte. The script installs slurm-wlm and munge when missing (needs root or password-less sudo;
# exit 77 = skipped otherwise). docs/cluster.md, docs/testing.md.
add_test(NAME Slurm.ArrayOfShardsMergesToTheUnshardedRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:vsgrasp_program> ${CMAKE_SOURCE_DIR})
set_tests_properties(Slurm.ArrayOfShardsMergesToTheUnshardedRun PROPERTIES
                     LABELS slurm
                     TIMEOUT 900
                     RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77)
