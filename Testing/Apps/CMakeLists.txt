# The command line: outputs, exit codes, refusal to overwrite, bad input.
add_test(NAME Mesh2Fab.App.CommandLine
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/test_command_line.py"
    "$<TARGET_FILE:mesh2fab>" "${mesh2fab_data}")
set_tests_properties(Mesh2Fab.App.CommandLine PROPERTIES LABELS "render" RESOURCE_LOCK display)

# The design check on real models (Scripts/quality_report.py), each reformed
# with the default fitting: the README's demo (the STEFAN chair to metal) on
# every goal of the report; and a fixed subset of the shared IKEA set (chairs,
# tables, desks, a shelf, a bench, a plant stand; STIG, whose rails went
# through its seat, GLENN, whose moulded shell became a block, and SMUSSLA
# and OMTANKSAM, whose tube feet went through what they carry), to wood and
# to metal, on the shares of runs this build reaches (measured over the
# subset: all 36 runs pass every goal: shape, box, floor and feet,
# floating, closed, stock, no pair overlapping by more than 0.5%, no joints
# colliding, every contact joined), so that a change that loses designs
# fails; and the angle stage
# leaving at most a quarter of the contacts it finds infeasible (9 before
# and 1 after over the subset). The
# report's own goals (hd95 and box in 90% of runs, the rest in all) are not
# all met yet; the whole report over all models is
# the script's, not the suite's.
add_test(NAME Mesh2Fab.Quality.DemoChair
  COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Scripts/quality_report.py" "${mesh2fab_data}"
    --mesh2fab "$<TARGET_FILE:mesh2fab>" --fit design --to metal --gate --strict --jobs 1
    --models ikea/chair_stefan)
add_test(NAME Mesh2Fab.Quality.RealModels
  COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Scripts/quality_report.py" "${mesh2fab_shared_data}"
    --mesh2fab "$<TARGET_FILE:mesh2fab>" --fit design --gate --skip-missing --jobs 2
    --shares shape=0.96,box=0.96,floor=0.96,floating=0.96,closed=0.96,stock=0.96,interference=0.96,collision=0.96,joined=0.96
    --angle-ratio 0.25
    --models Chair/stefan Chair/skogsta_2 Chair/norraker Chair/sigurd Chair/applaro_3 Table/jokkmokk Table/lack
      Table/bjorkudden Table/nesna Desk/fredrik Desk/alex Shelf/laiva Bench/sjalland Misc/satsumas
      Chair/stig Chair/glenn Misc/smussla Chair/omtanksam)
set_tests_properties(Mesh2Fab.Quality.RealModels PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 1200)

# A reform writes the same files whatever the state of its heap.
add_test(NAME Mesh2Fab.App.SameWhateverTheHeap
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/test_same_whatever_the_heap.py"
    "$<TARGET_FILE:mesh2fab>" "${mesh2fab_data}")
set_tests_properties(Mesh2Fab.App.SameWhateverTheHeap PROPERTIES PROCESSORS 2 TIMEOUT 600)
