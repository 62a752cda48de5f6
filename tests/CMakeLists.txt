include(GoogleTest)
add_executable(rpb_tests
  learning/configuration_test.cpp
  learning/coverage_set_test.cpp
  learning/distance_test.cpp
  learning/experiment_test.cpp
  learning/ols_test.cpp
  learning/parallel_test.cpp
  learning/pareto_test.cpp
  learning/model_gap_test.cpp
  learning/planning_test.cpp
  learning/rfpb_test.cpp
  learning/tlo_test.cpp
  learning/preferences_test.cpp
  learning/protocol_test.cpp
  learning/robustness_test.cpp
  learning/rpb_test.cpp
  learning/sql_test.cpp
  learning/world_batch_test.cpp
  physics/free_scene_test.cpp
  physics/scene_test.cpp
  worlds/floor_test.cpp
  worlds/force_test.cpp
  worlds/debris_test.cpp
  worlds/pursuit_test.cpp
  worlds/agreement_test.cpp
  worlds/determinism_test.cpp
  worlds/dst_test.cpp
  worlds/events_test.cpp
  worlds/input_test.cpp
  worlds/layout_test.cpp
  worlds/map_file_test.cpp
  worlds/parse_test.cpp
  worlds/relocation_test.cpp
  worlds/reward_bounds_test.cpp
  worlds/rng_test.cpp
  worlds/rg_test.cpp
  worlds/rg3_test.cpp
  worlds/sar_test.cpp
  worlds/state_encoding_test.cpp
  worlds/world_test.cpp)
target_link_libraries(rpb_tests PRIVATE rpb::learning rpb::worlds rpb::physics fmt::fmt GTest::gtest_main)
gtest_discover_tests(rpb_tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:rpb>)
# Scenario records hold contents; golden check's exit statuses and hash checks (tests/apps/scenario_records_test.sh).
add_test(NAME cli_scenario_records COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/scenario_records_test.sh $<TARGET_FILE:rpb>)
# The bad-input corpus (tests/apps/bad_inputs.tsv): one exact error line each, nothing created or changed.
add_test(NAME cli_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/bad_input_test.sh $<TARGET_FILE:rpb>
                                     ${CMAKE_CURRENT_SOURCE_DIR}/apps/bad_inputs.tsv)
set_tests_properties(cli_bad_inputs PROPERTIES TIMEOUT 900)
# kill -9 at seeded random moments of rpb run: old or new complete run, a rerun byte-identical.
add_test(NAME cli_kill COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/kill_test.sh $<TARGET_FILE:rpb> 14 12)
set_tests_properties(cli_kill PROPERTIES TIMEOUT 600)
# The same for rpb experiment (resumed) and rpb merge (run again), and two commands on one folder.
add_test(NAME cli_experiment_kill COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/experiment_kill_test.sh $<TARGET_FILE:rpb> 14 8)
set_tests_properties(cli_experiment_kill PROPERTIES TIMEOUT 600)
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})

# Scene extraction needs no GL; everything that opens OSMesa or OpenCV carries the label `osmesa`.
add_executable(rpb_render_tests render/draw_list_test.cpp)
target_link_libraries(rpb_render_tests PRIVATE rpb::render rpb::worlds GTest::gtest_main)
gtest_discover_tests(rpb_render_tests DISCOVERY_TIMEOUT 60)

add_executable(rpb_osmesa_tests render/render_test.cpp)
target_link_libraries(rpb_osmesa_tests PRIVATE rpb::render rpb::worlds GTest::gtest_main)
gtest_discover_tests(rpb_osmesa_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS osmesa)
# The MP4 itself, read by ffprobe: faststart, keyframes at most 2 s apart, BT.601 yuv420p tags.
add_test(NAME render_video_file COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/video_file_test.sh $<TARGET_FILE:rpb>)
set_tests_properties(render_video_file PROPERTIES LABELS osmesa)
# The pinned golden runs of the force dynamics (tests/golden/README.md).
foreach(golden sar-force sar-force-rpb dst-current rg-pursuit)
  add_test(NAME golden_${golden} COMMAND $<TARGET_FILE:rpb> golden check ${CMAKE_CURRENT_SOURCE_DIR}/golden/${golden}.golden.json)
endforeach()
add_test(NAME render_reuse COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/reuse_test.sh $<TARGET_FILE:rpb>)
set_tests_properties(render_reuse PROPERTIES LABELS osmesa)
# The experiment report opened in headless Chromium: images decode, videos play, no console error.
add_test(NAME render_report_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/report_browser_test.sh $<TARGET_FILE:rpb> ${PROJECT_SOURCE_DIR})
set_tests_properties(render_report_browser PROPERTIES LABELS osmesa TIMEOUT 600)

# The experiment driver at quick scale: sharded (sweeps, merge, comparisons, merge) equals unsharded.
add_test(NAME experiment_shards
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/shard_check.sh $<TARGET_FILE:rpb> 3 --world dst --backend grid --scale quick)
# The quick scale of the whole programme (three worlds, Bullet) and its figures.
add_test(NAME experiment_quick COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/quick_check.sh $<TARGET_FILE:rpb>)
set_tests_properties(experiment_quick PROPERTIES TIMEOUT 900)
# The paired statistics of the physical-drift comparison, against hand-computed p-values.
add_test(NAME physical_stats COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/physical_stats_test.sh ${PROJECT_SOURCE_DIR})
# The claims' verdicts (scripts/verdicts.py): differences, equivalences and one Holm family per experiment,
# against hand-computed p-values on a hand-made folder; unpaired and missing folders refused in one line.
add_test(NAME verdicts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/verdicts_test.sh ${PROJECT_SOURCE_DIR})
# The figures of the physical-drift comparison and of the model gap, drawn from hand-made CSVs: PNGs
# that decode at the size of their panels; bad input refused in one line, writing nothing.
add_test(NAME result_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/figures_test.sh ${PROJECT_SOURCE_DIR})

# The installed package from projects of their own (tests/consumer/): each test installs this
# build into a temporary prefix and builds and runs a consumer against it. The worlds and runs
# consumers must not look for OSMesa or OpenCV; the render consumer opens OSMesa.
if(RPB_INSTALL)
  set(RPB_CONSUMER_ARGS "cmake=${CMAKE_COMMAND}" "generator=${CMAKE_GENERATOR}" "make=${CMAKE_MAKE_PROGRAM}"
                        "cxx=${CMAKE_CXX_COMPILER}" "config=$<CONFIG>")
  add_test(NAME consumer_worlds
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/consumer/worlds dst_step ${RPB_CONSUMER_ARGS} "absent=osmesa|opencv")
  add_test(NAME consumer_runs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/consumer/runs scenario_step ${RPB_CONSUMER_ARGS} "absent=osmesa|opencv")
  add_test(NAME consumer_render
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/consumer/render dst_frame ${RPB_CONSUMER_ARGS})
  set_tests_properties(consumer_render PROPERTIES LABELS osmesa)
endif()

# The Python package (python/, docs/python.md), by pytest on the build tree's package. Gymnasium
# is not a Debian package: RPB_GYMNASIUM_PATH, a folder holding its source, is put on sys.path by
# the tests alone where it exists; elsewhere the Gymnasium checks skip with a message.
if(RPB_BUILD_PYTHON)
  set(RPB_GYMNASIUM_PATH ${PROJECT_SOURCE_DIR}/../shared/peers/python CACHE PATH
      "A folder holding Gymnasium's source, for the Python tests only")
  foreach(suite env vector learn render gymnasium docs)
    add_test(NAME python_${suite}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RPB_EXE=$<TARGET_FILE:rpb>;RPB_GYMNASIUM_PATH=${RPB_GYMNASIUM_PATH};PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 900)
  endforeach()
  set_tests_properties(python_render python_gymnasium python_docs PROPERTIES LABELS osmesa)
  add_test(NAME python_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/install_test.sh ${PROJECT_BINARY_DIR}
                                       ${Python_EXECUTABLE})
  set_tests_properties(python_install PROPERTIES LABELS osmesa)
endif()
