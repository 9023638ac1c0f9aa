# Tests of the fracas executable: input errors, rank-count independence, checkpoint/restart.
set(python /usr/bin/python3)
foreach(name input_errors output_times output_fields stations hostile_scenes stability nucleation_patch ranks restart planar_ruptures damage_ruptures depth_series complex_faults study open_question_studies traces multirate)
  add_test(NAME app_${name}
           COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py --fracas $<TARGET_FILE:fracas_app>
                   --mpirun ${FRACAS_MPIEXEC})
endforeach()
set_tests_properties(app_input_errors PROPERTIES LABELS "app;input")
set_tests_properties(app_output_times PROPERTIES LABELS "app;output;restart")
set_tests_properties(app_stations PROPERTIES LABELS "app;output;physics;mpi;restart" PROCESSORS 2)
set_tests_properties(app_output_fields PROPERTIES LABELS "app;output;interfaces;mpi" PROCESSORS 2)
set_tests_properties(app_hostile_scenes PROPERTIES LABELS "app;input;restart;reliability")
# Hard cases stay numerically stable (docs/stability.md): about 100 s on one core.
set_tests_properties(app_stability PROPERTIES LABELS "app;physics;stability" TIMEOUT 900)
set_tests_properties(app_ranks PROPERTIES LABELS "app;mpi" PROCESSORS 2)
set_tests_properties(app_restart PROPERTIES LABELS "app;restart;mpi" PROCESSORS 2)
# Multi-rate stepping against the single-rate step (docs/multirate.md).
set_tests_properties(app_multirate PROPERTIES LABELS "app;physics;interfaces;mpi;restart" PROCESSORS 2)

# docs/input.md is generated from the parameter declarations: it must be current.
add_test(NAME docs_input_current
         COMMAND sh -c "$<TARGET_FILE:fracas_app> --print-parameters | diff -u ${PROJECT_SOURCE_DIR}/docs/input.md -")
set_tests_properties(docs_input_current PROPERTIES LABELS "app;docs")
set_tests_properties(app_planar_ruptures PROPERTIES LABELS "app;physics;faults")
set_tests_properties(app_nucleation_patch PROPERTIES LABELS "app;physics;faults")

# The rupture-velocity analysis against synthetic rupture times with known answers (no fracas run).
add_test(NAME rupture_analysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rupture_analysis.py)
set_tests_properties(rupture_analysis PROPERTIES LABELS "unit;faults")
set_tests_properties(app_damage_ruptures PROPERTIES LABELS "app;physics;interfaces;mpi;restart" PROCESSORS 2)
set_tests_properties(app_depth_series PROPERTIES LABELS "app;interfaces")
# The fracture traces as a time series, read back from traces.h5 and traces.xmf (and ParaView where installed).
set_tests_properties(app_traces PROPERTIES LABELS "app;interfaces;restart;mpi" PROCESSORS 2)

# The rough-fault generator (scripts/fault_geometry.py): its spectrum and seeds (no fracas run).
add_test(NAME rough_fault COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rough_fault.py)
set_tests_properties(rough_fault PROPERTIES LABELS "unit;faults")
set_tests_properties(app_complex_faults PROPERTIES LABELS "app;physics;faults;mpi" PROCESSORS 2)

# The OpenMP build only: a whole run on 1 and 2 threads, and against a Serial build's fracas (docs/backends.md).
if(Kokkos_DEVICES MATCHES "OPENMP")
  set(FRACAS_SERIAL_BINARY "${PROJECT_SOURCE_DIR}/build/app/fracas" CACHE FILEPATH
      "fracas of a Serial build, for the OpenMP build's backend comparison")
  add_test(NAME app_backends
           COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/test_backends.py --fracas $<TARGET_FILE:fracas_app>
                   --mpirun ${FRACAS_MPIEXEC})
  set_tests_properties(app_backends PROPERTIES LABELS "app;portability" PROCESSORS 2
                       ENVIRONMENT "FRACAS_SERIAL_BINARY=${FRACAS_SERIAL_BINARY}")
endif()
# The parametric-study driver (scripts/study.py): its metrics on synthetic results, and a two-case study.
set_tests_properties(app_study PROPERTIES LABELS "app;studies")
# One tiny case of each open-question study (input/studies/kink_angle.xml, kink_angle_depth.xml, stepover_jump.xml,
# rough_ensemble.xml).
set_tests_properties(app_open_question_studies PROPERTIES LABELS "app;studies")
# The study metrics and the study table's groups on synthetic results with known answers (no fracas run).
add_test(NAME study_metrics COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_study_metrics.py)
set_tests_properties(study_metrics PROPERTIES LABELS "unit;studies")
# The open questions' metrics (scripts/fault_metrics.py) on synthetic traces and profiles (no fracas run).
add_test(NAME fault_metrics COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_fault_metrics.py)
set_tests_properties(fault_metrics PROPERTIES LABELS "unit;studies;faults")
# The answers from the open-question studies' tables (scripts/open_questions.py) on synthetic rows.
add_test(NAME open_questions COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_open_questions.py)
set_tests_properties(open_questions PROPERTIES LABELS "unit;studies")
