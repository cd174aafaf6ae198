# SPDX-License-Identifier: BSD-3-Clause
# Map builds, map evaluations and collision analyses shared by the ranks of an MPI job, against
# single-process runs; and the refusal of launches a command cannot share.
set(MPI_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/maps)
set(UR5_LIKE ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf)

if(REULEAUX_MPI)
  function(reuleaux_mpi_test name case urdf)
    add_test(NAME mpi.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_map.sh ${case}
                     $<TARGET_FILE:reuleaux_cli> ${MPIEXEC_EXECUTABLE} ${urdf}
                     ${MPI_TEST_DIR}/${name} ${ARGN})
    # Each job runs up to three ranks on the machine's cores.
    set_tests_properties(mpi.${name} PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)
  endfunction()
  function(reuleaux_mpi_command_test name case urdf)
    add_test(NAME mpi.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_commands.sh ${case}
                     $<TARGET_FILE:reuleaux_cli> ${MPIEXEC_EXECUTABLE} ${urdf}
                     ${MPI_TEST_DIR}/${name})
    set_tests_properties(mpi.${name} PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)
  endfunction()
  reuleaux_mpi_command_test(evaluate_identical evaluate ${UR5_LIKE})
  reuleaux_mpi_command_test(collision_identical collision ${UR5_LIKE})
  reuleaux_mpi_command_test(commands_error_on_one_rank errors ${UR5_LIKE})
  reuleaux_mpi_test(map_identical identical ${UR5_LIKE}
                    --resolution 0.15 --radius 0.9 --chunk 8)
  # Large enough (a few seconds) that the signal lands while the ranks are still working.
  reuleaux_mpi_test(map_resume_after_kill resume ${UR5_LIKE}
                    --resolution 0.07 --radius 0.9 --chunk 16)
  reuleaux_mpi_test(map_error_on_one_rank errors ${UR5_LIKE}
                    --resolution 0.2 --radius 0.8)
  # The real Panda (7 joints, numeric IK, self-collision), when the shared robots are present.
  reuleaux_mpi_test(map_identical_panda identical-np2 ${REULEAUX_SHARED_DIR}/robots/panda/panda.urdf
                    --srdf ${REULEAUX_SHARED_DIR}/robots/panda/panda.srdf --tip panda_hand_tcp
                    --resolution 0.25 --radius 0.75 --samples fibonacci:8 --chunk 2)
  # A 4-D map is built by one process: launched as two, map create --type 4d refuses.
  add_test(NAME mpi.map4d_refused
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:reuleaux_cli>
                   "-DARGS=map;create;${UR5_LIKE};--type;4d;-o;${MPI_TEST_DIR}/refused_4d.h5"
                   -DEXIT=1 "-DERR=refused_4d.h5: a 4-D map is built by one process"
                   "-DENV=OMPI_COMM_WORLD_SIZE=2"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
endif()

# Launched as two processes, a command that does not share its work refuses (without MPI: every
# command).
if(REULEAUX_MPI)
  set(refused_command map info ${PROJECT_SOURCE_DIR}/tests/data/planar_2r.urdf)
  set(refusal "`reuleaux map info` does not share its work between processes")
else()
  set(refused_command map create ${PROJECT_SOURCE_DIR}/tests/data/planar_2r.urdf
      -o ${MPI_TEST_DIR}/refused.h5)
  set(refusal "this reuleaux was built without MPI")
endif()
if(NOT REULEAUX_MPI)
  # The commands an MPI build shares are refused too.
  add_test(NAME mpi.refuses_collision_analyse_without_mpi
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:reuleaux_cli>
                   "-DARGS=collision;analyse;${PROJECT_SOURCE_DIR}/tests/data/planar_2r.urdf;-o;${MPI_TEST_DIR}/refused.yaml"
                   -DEXIT=1 "-DERR=launched as one of 3 processes .*${refusal}"
                   "-DENV=OMPI_COMM_WORLD_SIZE=3"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
endif()
add_test(NAME mpi.refuses_what_it_cannot_share
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:reuleaux_cli> "-DARGS=${refused_command}"
                 -DEXIT=1 "-DERR=launched as one of 2 processes .*${refusal}"
                 "-DENV=OMPI_COMM_WORLD_SIZE=2"
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
reuleaux_tests_use_build_cache()
