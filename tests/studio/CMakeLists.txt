# tests of src/studio (see tests/CMakeLists.txt for mnemo_test): the server in process on 127.0.0.1
# at a port the system chooses, and `mnemo studio` itself as a child process.
set(studio_test_deps mnemo_studio mnemo_beast_http_client nlohmann_json::nlohmann_json fmt::fmt)
mnemo_test(test_studio_files SOURCES test_studio_files.cpp test_static_files.cpp DEPS ${studio_test_deps})
mnemo_test(test_studio_compile SOURCES test_studio_compile.cpp DEPS ${studio_test_deps})
mnemo_test(test_studio_jobs SOURCES test_studio_jobs.cpp DEPS ${studio_test_deps})
mnemo_test(test_studio_live SOURCES test_studio_live.cpp DEPS ${studio_test_deps})
mnemo_test(test_studio_cli SOURCES test_studio_cli.cpp DEPS ${studio_test_deps})
mnemo_test(test_studio_guard SOURCES test_studio_guard.cpp DEPS ${studio_test_deps})
# Live runs on a robot: the stand-in rosbridge robot of tests/robot (a real server on 127.0.0.1).
mnemo_test(test_studio_robot SOURCES test_studio_robot.cpp DEPS ${studio_test_deps} mnemo_stand_in)
# Faults (#28): deleted and killed syntheses, vanishing clients, a 100 MB body, slow-loris clients.
mnemo_test(test_studio_faults SOURCES test_studio_faults.cpp DEPS ${studio_test_deps} mnemo_stand_in)
mnemo_test(test_manual_sensors SOURCES test_manual_sensors.cpp DEPS mnemo_sim)
mnemo_test(test_symbolic_child SOURCES test_symbolic_child.cpp DEPS mnemo_studio)
# They compare with, or run, the built command; the studio's children are `mnemo studio-child`.
foreach(t test_studio_files test_studio_compile test_studio_jobs test_studio_live test_studio_cli test_studio_guard
          test_studio_robot test_studio_faults test_symbolic_child)
  add_dependencies(${t} mnemo)
endforeach()
