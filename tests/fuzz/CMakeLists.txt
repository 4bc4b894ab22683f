# The seed corpus of the fuzz targets (bench/fuzz/corpus/<target>/) replayed through the
# loaders with the normal compiler: every input must give a result or an InputError.
freerun_fuzz_targets(replay "")
foreach(t json_loaders record_csv polymesh gmsh)
  add_test(NAME fuzz_replay_${t} COMMAND fuzz_${t}_replay ${PROJECT_SOURCE_DIR}/bench/fuzz/corpus/${t})
  set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS "fuzz")
endforeach()
