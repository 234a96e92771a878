# libFuzzer targets (clang, -DVESSELMORPH_FUZZ=ON): each runs for a short, bounded time as a test,
# starting from the seed corpus here; new inputs go to a scratch folder in the build tree.
set(fuzz_seconds 15 CACHE STRING "How long each fuzz test runs")
foreach (target IN ITEMS ZeroDJson FlowFile CenterlineGraph OutletFiles)
  add_executable(Fuzz${target} Fuzz${target}.cxx)
  target_compile_options(Fuzz${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(Fuzz${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(Fuzz${target} PRIVATE VesselMorphZeroD VesselMorphCore)
endforeach ()
set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
foreach (pair IN ITEMS "ZeroDJson:zerod_json" "FlowFile:flow_file" "CenterlineGraph:centerline"
    "OutletFiles:outlet_files")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 target)
  list(GET pair 1 folder)
  set(scratch "${CMAKE_CURRENT_BINARY_DIR}/corpus-${folder}")
  file(MAKE_DIRECTORY "${scratch}")
  add_test(NAME Fuzz.${target}
    COMMAND Fuzz${target} -max_total_time=${fuzz_seconds} -rss_limit_mb=2048 -timeout=10 "${scratch}" "${corpus}/${folder}")
endforeach ()
