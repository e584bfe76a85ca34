cmake_minimum_required(VERSION 3.18)
project(pbound VERSION 0.9.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
include(GNUInstallDirs)  # make install: bin/, share/man/man1, share/bash-completion, share/pbound (prefix /usr/local)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(CGAL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED)
find_library(GMPXX_LIB gmpxx REQUIRED)
find_library(GMP_LIB gmp REQUIRED)
find_library(MPFR_LIB mpfr REQUIRED)  # directed-rounding powers and roots (interval/interval.cpp, interval_root.cpp)

# One library per layer, one layer per folder of src/ (README, Layout). Each library links only
# the layers below it, as the table in tests/test_layers.cpp allows; that test checks the
# includes, and the links recorded here (build/layer-links.txt, written below). Each layer is
# also linked alone into a shared library with no undefined symbol (pbound_link_checks), so a
# call into a layer it does not link fails the build. Adding a file needs no edit here. CGAL
# is confined to exact/real_roots.cpp.
function(pbound_record_layer target folder)  # for layer-links.txt
  set_property(GLOBAL APPEND PROPERTY PBOUND_LAYER_TARGETS "${target}=${folder}")
endfunction()
# pbound_layer(name folder [sources...]): the folder's *.cpp unless sources are given.
function(pbound_layer name folder)
  set(srcs ${ARGN})
  if(NOT srcs)
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${folder}/*.cpp)
  endif()
  add_library(${name} STATIC ${srcs})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module too
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  # -frounding-math: CGAL's interval filters switch the rounding mode (pbound's own Interval
  # does not: interval/widened_rounding.h).
  target_compile_options(${name} PRIVATE -Wall -Wextra -frounding-math)
  pbound_record_layer(${name} ${folder})
endfunction()

# exact/, in two libraries. The exact core: GMP rationals, polynomials, the linear algebra and
# sparse multivariate polynomials the checker needs, and the text of feedback laws; the
# operations on the same types that only the producer uses are in files of their own
# (*_producer.cpp, rational_input.cpp, rational_rounding.cpp, matrix_algebra.cpp), outside it. GMP only:
# no CGAL, no MPFR (tests/test_trusted_base.cpp compiles the checker's sources and checks that
# no header of those libraries is read).
set(PBOUND_EXACT_CORE rational poly linear_algebra mpoly feedback_text)
set(PBOUND_EXACT_CORE_SOURCES "")
foreach(f ${PBOUND_EXACT_CORE})
  list(APPEND PBOUND_EXACT_CORE_SOURCES ${CMAKE_SOURCE_DIR}/src/exact/${f}.cpp)
endforeach()
add_library(pbound_exact_core STATIC ${PBOUND_EXACT_CORE_SOURCES})
set_target_properties(pbound_exact_core PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module too
target_include_directories(pbound_exact_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(pbound_exact_core PRIVATE -Wall -Wextra)
target_link_libraries(pbound_exact_core PUBLIC ${GMPXX_LIB} ${GMP_LIB})
pbound_record_layer(pbound_exact_core exact)
# The rest of exact/: root isolation (CGAL), algebraic numbers, extrema, half planes, ...
file(GLOB PBOUND_EXACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/exact/*.cpp)
list(REMOVE_ITEM PBOUND_EXACT_SOURCES ${PBOUND_EXACT_CORE_SOURCES})
pbound_layer(pbound_exact exact ${PBOUND_EXACT_SOURCES})
target_link_libraries(pbound_exact PUBLIC pbound_exact_core CGAL::CGAL ${MPFR_LIB} ${GMPXX_LIB} ${GMP_LIB})

# Outward-rounded intervals over doubles (Boost.Interval, MPFR for powers and roots), interval
# gradients and Taylor models.
pbound_layer(pbound_interval interval)
target_link_libraries(pbound_interval PUBLIC pbound_exact_core ${MPFR_LIB} Boost::boost)

# Exact values in JSON output: "p/q" strings with a double beside them (docs/output-format.md).
pbound_layer(pbound_json json)
target_link_libraries(pbound_json PUBLIC pbound_exact nlohmann_json::nlohmann_json)

# The paper's certificates.
pbound_layer(pbound_certify certify)
target_link_libraries(pbound_certify PUBLIC pbound_interval pbound_exact)

# Jets, closed loops, the simulator (Boost.Odeint), the recording scalar.
pbound_layer(pbound_numeric numeric)
target_link_libraries(pbound_numeric PUBLIC pbound_certify pbound_interval Boost::boost)

# Specs (JSON) to validated problems.
pbound_layer(pbound_input input)
target_link_libraries(pbound_input PUBLIC pbound_certify nlohmann_json::nlohmann_json)

# The examples shipped in examples/ and the feedbacks that fail the paper's premises.
pbound_layer(pbound_catalog catalog)
target_link_libraries(pbound_catalog PUBLIC pbound_input pbound_numeric)
target_compile_definitions(pbound_catalog PRIVATE PBOUND_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
  PBOUND_INSTALLED_EXAMPLES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/pbound/examples")

# Searches and tight certificates (Eigen, NLopt, Ipopt).
pbound_layer(pbound_optimize optimize)
target_link_libraries(pbound_optimize PUBLIC pbound_catalog pbound_json
  Eigen3::Eigen NLopt::nlopt PkgConfig::IPOPT fmt::fmt)

# The proof format (facts, rule table, the grammar of exact numbers, reading logs): no
# certificate code.
pbound_layer(pbound_proof_format proof/format)
target_link_libraries(pbound_proof_format PUBLIC pbound_exact_core nlohmann_json::nlohmann_json)

# The producer's side of the proof format: the facts of each certificate.
pbound_layer(pbound_proof_emit proof/emit)
target_link_libraries(pbound_proof_emit PUBLIC pbound_optimize pbound_proof_format fmt::fmt)
target_compile_definitions(pbound_proof_emit PRIVATE PBOUND_VERSION="${PROJECT_VERSION}")  # the producer named in a log's header

# The independent checker: exact/ and the proof format only, never certify/.
pbound_layer(pbound_check check)
target_link_libraries(pbound_check PUBLIC pbound_proof_format pbound_exact_core)

# pbound-check: the checker as a program of its own (the code `pbound check` runs), linked
# from the checker, the proof format and the exact core only.
add_executable(pbound-check ${CMAKE_SOURCE_DIR}/src/cli/check_main.cpp ${CMAKE_SOURCE_DIR}/src/cli/run_budget.cpp)
target_link_libraries(pbound-check PRIVATE pbound_check Threads::Threads)
target_compile_options(pbound-check PRIVATE -Wall -Wextra)
target_compile_definitions(pbound-check PRIVATE PBOUND_VERSION="${PROJECT_VERSION}")
pbound_record_layer(pbound-check cli)

# Every layer below the front ends, for the tests.
add_library(pbound_core INTERFACE)
target_link_libraries(pbound_core INTERFACE pbound_proof_emit pbound_check)
pbound_record_layer(pbound_core -)  # in no layer: no layer may link it

# Optional: the branch-and-bound across the ranks of an MPI job (src/distributed/). Without
# MPI the build, and pbound, are as they would be without this block.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  pbound_layer(pbound_distributed distributed)
  target_link_libraries(pbound_distributed PUBLIC pbound_optimize MPI::MPI_CXX)
endif()

# The front ends: the CLI's commands (main.cpp, cmd_*.cpp) over pbound_frontend, the reports
# and the commands' shared computations (certify_run.h, ...), which the Python module links too.
file(GLOB PBOUND_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
list(REMOVE_ITEM PBOUND_CLI_SOURCES ${CMAKE_SOURCE_DIR}/src/cli/check_main.cpp)
set(PBOUND_COMMAND_SOURCES ${PBOUND_CLI_SOURCES})
list(FILTER PBOUND_COMMAND_SOURCES INCLUDE REGEX "/(main|cmd_[a-z]+)\\.cpp$")
list(REMOVE_ITEM PBOUND_CLI_SOURCES ${PBOUND_COMMAND_SOURCES})
add_library(pbound_frontend STATIC ${PBOUND_CLI_SOURCES})
set_target_properties(pbound_frontend PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(pbound_frontend PUBLIC pbound_proof_emit pbound_check CLI11::CLI11 fmt::fmt)
target_compile_options(pbound_frontend PRIVATE -Wall -Wextra)
target_compile_definitions(pbound_frontend PRIVATE PBOUND_VERSION="${PROJECT_VERSION}")
pbound_record_layer(pbound_frontend cli)
add_executable(pbound ${PBOUND_COMMAND_SOURCES})
target_link_libraries(pbound PRIVATE pbound_frontend)
target_compile_options(pbound PRIVATE -Wall -Wextra)
target_compile_definitions(pbound PRIVATE PBOUND_VERSION="${PROJECT_VERSION}")
if(MPI_CXX_FOUND)
  target_link_libraries(pbound PRIVATE pbound_distributed)
  target_compile_definitions(pbound PRIVATE PBOUND_WITH_MPI)
endif()
pbound_record_layer(pbound cli)

# The man page (help2man, from `pbound --help-all` and docs/pbound.h2m) and the bash completion
# (from the same help), built with pbound and installed by `make install`.
find_program(HELP2MAN help2man REQUIRED)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/pbound.1
  COMMAND ${HELP2MAN} --no-info --help-option=--help-all --version-option=--version
          --name=certified\ bounds\ on\ a\ feedback\ and\ its\ time\ derivatives
          --include=${CMAKE_SOURCE_DIR}/docs/pbound.h2m --output=${CMAKE_BINARY_DIR}/pbound.1 $<TARGET_FILE:pbound>
  DEPENDS pbound ${CMAKE_SOURCE_DIR}/docs/pbound.h2m
  COMMENT "Generating the man page pbound.1 (help2man)")
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/pbound.bash
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/make-bash-completion.sh $<TARGET_FILE:pbound> > ${CMAKE_BINARY_DIR}/pbound.bash
  DEPENDS pbound ${CMAKE_SOURCE_DIR}/scripts/make-bash-completion.sh
  COMMENT "Generating the bash completion pbound.bash")
add_custom_target(pbound_docs ALL DEPENDS ${CMAKE_BINARY_DIR}/pbound.1 ${CMAKE_BINARY_DIR}/pbound.bash)

install(TARGETS pbound pbound-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_BINARY_DIR}/pbound.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_BINARY_DIR}/pbound.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME pbound)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pbound/examples FILES_MATCHING PATTERN "*.json" PATTERN "*.py")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pbound/schemas)

enable_testing()
file(GLOB PBOUND_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
list(APPEND PBOUND_TEST_SOURCES ${CMAKE_SOURCE_DIR}/src/cli/output_files.cpp)  # tests/test_output_files.cpp
if(NOT MPI_CXX_FOUND OR NOT MPIEXEC_EXECUTABLE)
  list(REMOVE_ITEM PBOUND_TEST_SOURCES ${CMAKE_SOURCE_DIR}/tests/test_mpi_search.cpp)  # runs pbound under mpirun
endif()
add_executable(pbound_tests ${PBOUND_TEST_SOURCES})
target_link_libraries(pbound_tests PRIVATE pbound_core GTest::gtest GTest::gtest_main)
target_compile_options(pbound_tests PRIVATE -Wall -Wextra)
# The schema tests run tests/validate_json.py with Debian's python3 and python3-jsonschema.
find_program(PBOUND_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PBOUND_PYTHON3 python3 REQUIRED)
target_compile_definitions(pbound_tests PRIVATE
  PBOUND_BINARY="$<TARGET_FILE:pbound>"
  PBOUND_CHECK_BINARY="$<TARGET_FILE:pbound-check>"
  PBOUND_FIXTURE_DIR="${CMAKE_BINARY_DIR}/test-fixtures"
  PBOUND_LAYER_LINKS="${CMAKE_BINARY_DIR}/layer-links.txt"
  PBOUND_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PBOUND_PYTHON3="${PBOUND_PYTHON3}"
  PBOUND_MPIEXEC="${MPIEXEC_EXECUTABLE}")
# Logs the tests share (tests/test_support.h shared_proof_log) belong to one build of pbound.
add_custom_command(TARGET pbound POST_BUILD COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/test-fixtures)
add_dependencies(pbound_tests pbound pbound-check pbound_docs)  # the tests run the binaries and read the man page
include(GoogleTest)
# Labels (ctest -L unit, -L cli, -L python, -LE slow): "cli" for the suites of the test files
# that run the built programs (run_pbound, the binaries' paths, the shared proof logs), "unit"
# for the rest, "python" for the pytest files; "slow" besides for the tests below, each of
# which took 5 s or more in every run alone (ctest -j1 --timing, Release, a 2-core machine);
# several others take 4 to 6 s, depending on the machine's load.
set(PBOUND_SLOW_TESTS
  JsonSchemas.TuneOutputOfEveryExampleMatchesItsSchemaAndTheNamingRule
  SpecMutation.EveryMutatedSpecIsAcceptedOrRefusedWithOneLineInProcess
  ReportFiles.ChromiumRendersThePageWithEveryImageLoaded
  ChainEdgeCases.AcceptedChainSpecFinishesOrIsRefusedInReasonableTime
  Budgets.SkewSystemWithFractionalAlphaEndsWithinItsTimeBudget
  Budgets.ExpansionThatOutgrowsTheMemoryBudgetStopsWithOneLine
  Budgets.AStalledReaderEndsTheRunAfterTheWritingAllowanceAndASlowOneGetsTheWholeResult
  MpiSearch.TuneTightOnTwoRanksBracketsTheSameLambdaAsOneProcess
  ShardCombination.EverySlabOfTheTripleIntegratorCertifiesAndTheSlabsCombine
  TrustedBase.NoSourceOfPboundCheckReadsAHeaderOfTheProducersLibraries
  python.test_results_match_cli)
set(PBOUND_CLI_SUITES "")
foreach(src ${PBOUND_TEST_SOURCES})
  if(NOT src MATCHES "/tests/[^/]+\\.cpp$")
    continue()
  endif()
  file(READ ${src} text)
  if(NOT text MATCHES "run_pbound|run_check|PBOUND_BINARY|PBOUND_CHECK_BINARY|shared_proof_log|std::system")
    continue()
  endif()
  string(REGEX MATCHALL "\nTEST(_F|_P)?\\([A-Za-z0-9_]+," heads "${text}")
  foreach(h ${heads})
    string(REGEX REPLACE ".*\\(([A-Za-z0-9_]+),.*" "\\1" suite "${h}")
    list(APPEND PBOUND_CLI_SUITES "${suite}.*")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES PBOUND_CLI_SUITES)
list(JOIN PBOUND_CLI_SUITES ":" PBOUND_CLI_FILTER)
set(PBOUND_SLOW_CLI "")
set(PBOUND_SLOW_UNIT "")
foreach(t ${PBOUND_SLOW_TESTS})
  string(REGEX REPLACE "\\..*" ".*" suite "${t}")
  if(t MATCHES "^python\\.")
    continue()
  elseif(suite IN_LIST PBOUND_CLI_SUITES)
    list(APPEND PBOUND_SLOW_CLI ${t})
  else()
    list(APPEND PBOUND_SLOW_UNIT ${t})
  endif()
endforeach()
list(JOIN PBOUND_SLOW_CLI ":" PBOUND_SLOW_CLI_FILTER)
list(JOIN PBOUND_SLOW_UNIT ":" PBOUND_SLOW_UNIT_FILTER)
# One discovery per label set (a discovery gives all its tests the same labels).
gtest_discover_tests(pbound_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${PBOUND_CLI_FILTER}-${PBOUND_SLOW_CLI_FILTER}"
                     PROPERTIES TIMEOUT 600 LABELS cli)
gtest_discover_tests(pbound_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${PBOUND_CLI_FILTER}:${PBOUND_SLOW_UNIT_FILTER}"
                     PROPERTIES TIMEOUT 600 LABELS unit)
# The slow ones keep their label and get "slow" too, set after discovery by slow-labels.cmake
# (a list value cannot pass through gtest_discover_tests' PROPERTIES).
foreach(label CLI UNIT)
  if(PBOUND_SLOW_${label}_FILTER)  # an empty filter would take every test
    gtest_discover_tests(pbound_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${PBOUND_SLOW_${label}_FILTER}"
                         TEST_LIST PBOUND_SLOW_${label}_TESTS PROPERTIES TIMEOUT 600)
  endif()
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/slow-labels.cmake [=[
foreach(label cli unit)
  string(TOUPPER ${label} upper)
  if(PBOUND_SLOW_${upper}_TESTS)
    set_tests_properties(${PBOUND_SLOW_${upper}_TESTS} PROPERTIES LABELS "${label};slow")
  endif()
endforeach()
]=])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_BINARY_DIR}/slow-labels.cmake)

file(GLOB PBOUND_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/benchmarks/*.cpp)
if(PBOUND_BENCH_SOURCES)
  add_executable(pbound_bench ${PBOUND_BENCH_SOURCES})
  target_link_libraries(pbound_bench PRIVATE pbound_frontend benchmark::benchmark)
  target_compile_definitions(pbound_bench PRIVATE
    PBOUND_BINARY="$<TARGET_FILE:pbound>"
    PBOUND_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(pbound_bench pbound)
endif()

# The report tests decode PNG figures and Chromium screenshots (libpng's simplified API).
find_package(PNG REQUIRED)
target_link_libraries(pbound_tests PRIVATE PNG::PNG)

# The Python package pbound: the module _pbound (src/python/, over pbound_frontend, the code the
# CLI runs) and the pure-Python half (python/pbound/), assembled in build/python/pbound, so that
# PYTHONPATH=build/python python3 -c "import pbound" works; make install puts the package in the
# site-packages of the Python it was built for.
set(Python_EXECUTABLE ${PBOUND_PYTHON3})
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(_pbound MODULE ${CMAKE_SOURCE_DIR}/src/python/module.cpp)
target_link_libraries(_pbound PRIVATE pbound_frontend)
target_compile_options(_pbound PRIVATE -Wall -Wextra)
target_compile_definitions(_pbound PRIVATE PBOUND_VERSION="${PROJECT_VERSION}")
set_target_properties(_pbound PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/pbound)
pbound_record_layer(_pbound python)
file(GLOB PBOUND_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/pbound/*)
set(PBOUND_PYTHON_COPIES "")
foreach(f ${PBOUND_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/pbound/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${f} ${CMAKE_BINARY_DIR}/python/pbound/${name} DEPENDS ${f})
  list(APPEND PBOUND_PYTHON_COPIES ${CMAKE_BINARY_DIR}/python/pbound/${name})
endforeach()
add_custom_target(pbound_python ALL DEPENDS _pbound ${PBOUND_PYTHON_COPIES})
# The site-packages folder relative to the install prefix (Debian: lib/python3.X/dist-packages,
# which Debian's python3 reads under /usr/local), so that an install under another prefix stays
# under it.
execute_process(COMMAND ${PBOUND_PYTHON3} -c
  "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); print(os.path.relpath(p, '/usr/local' if p.startswith('/usr/local/') else sys.prefix))"
  OUTPUT_VARIABLE PBOUND_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PBOUND_PYTHON_INSTALL_DIR ${PBOUND_PYTHON_SITE} CACHE PATH "where make install puts the Python package pbound, relative to the prefix")
install(TARGETS _pbound LIBRARY DESTINATION ${PBOUND_PYTHON_INSTALL_DIR}/pbound)
install(FILES ${PBOUND_PYTHON_FILES} DESTINATION ${PBOUND_PYTHON_INSTALL_DIR}/pbound)

# The Python tests (tests/python/, pytest) compare the package's results with the CLI's --json.
file(GLOB PBOUND_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
foreach(t ${PBOUND_PYTHON_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python.${name} COMMAND ${PBOUND_PYTHON3} -m pytest -q -p no:cacheprovider ${t})
  set(labels python)
  if(python.${name} IN_LIST PBOUND_SLOW_TESTS)
    list(APPEND labels slow)
  endif()
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 600 LABELS "${labels}" ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PBOUND_BINARY=$<TARGET_FILE:pbound>;PBOUND_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg")
endforeach()

# The checker written from docs/proof-format.md alone (tests/independent_checker/, Python
# standard library only) must give every golden log its stored outcome, accept the fresh
# recursion logs of the examples, and reject mutated logs at the fact pbound check rejects.
add_test(NAME independent_checker.golden_fresh_and_mutated_logs_get_pbound_checks_outcome
         COMMAND ${PBOUND_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/independent_checker/test_golden.py)
set_tests_properties(independent_checker.golden_fresh_and_mutated_logs_get_pbound_checks_outcome
  PROPERTIES TIMEOUT 600 LABELS cli ENVIRONMENT
  "PBOUND_BINARY=$<TARGET_FILE:pbound>;PBOUND_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

# The same checker on tight chain logs, with its own exact enclosures of U^(j): fresh honest logs
# are accepted leaf by leaf, a leaf claim set below U^(j) at a point of its box is rejected at
# the leaf where pbound check rejects it, a widened claim passes both (minutes: label slow).
add_test(NAME independent_checker.tight_honest_leaves_confirmed_false_claims_rejected_at_pbound_checks_leaf
         COMMAND ${PBOUND_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/independent_checker/test_tight.py)
set_tests_properties(independent_checker.tight_honest_leaves_confirmed_false_claims_rejected_at_pbound_checks_leaf
  PROPERTIES TIMEOUT 1800 LABELS "cli;slow" ENVIRONMENT
  "PBOUND_BINARY=$<TARGET_FILE:pbound>;PBOUND_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

# The same checker on tight shards given together: both checkers combine the honest sets alike
# (exact combined bounds, the same lines) and refuse or fail the same edited sets.
add_test(NAME independent_checker.tight_shards_combine_or_not_as_pbound_check_says
         COMMAND ${PBOUND_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/independent_checker/test_shards.py)
set_tests_properties(independent_checker.tight_shards_combine_or_not_as_pbound_check_says
  PROPERTIES TIMEOUT 300 LABELS "cli;slow" ENVIRONMENT
  "PBOUND_BINARY=$<TARGET_FILE:pbound>;PBOUND_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

# And on tight skew logs (any q, a metric, shards): honest leaves confirmed with its own exact
# Taylor forms, false claims and mutations rejected at the fact pbound check rejects.
add_test(NAME independent_checker.tight_skew_honest_leaves_confirmed_false_claims_rejected_at_pbound_checks_fact
         COMMAND ${PBOUND_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/independent_checker/test_tight_skew.py)
set_tests_properties(independent_checker.tight_skew_honest_leaves_confirmed_false_claims_rejected_at_pbound_checks_fact
  PROPERTIES TIMEOUT 300 LABELS "cli;slow" ENVIRONMENT
  "PBOUND_BINARY=$<TARGET_FILE:pbound>;PBOUND_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

# The layers' links, one line per target: "target folder link;link;..." (the direct links as
# target_link_libraries gave them), read by tests/test_layers.cpp. And each layer's library
# linked alone, all of it (whole archive), into a shared library that may leave no symbol
# undefined: a call into a layer the library does not link is an undefined symbol there.
get_property(PBOUND_LAYER_TARGETS GLOBAL PROPERTY PBOUND_LAYER_TARGETS)
set(PBOUND_LAYER_LINKS "")
add_custom_target(pbound_link_checks ALL)
file(WRITE ${CMAKE_BINARY_DIR}/link_check.cpp "// A shared library made of one layer's whole archive (CMakeLists.txt, pbound_link_checks).\n")
foreach(entry ${PBOUND_LAYER_TARGETS})
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 target)
  list(GET pair 1 folder)
  string(APPEND PBOUND_LAYER_LINKS "${target} ${folder} $<TARGET_PROPERTY:${target},LINK_LIBRARIES>\n")
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    add_library(${target}_link_check SHARED EXCLUDE_FROM_ALL ${CMAKE_BINARY_DIR}/link_check.cpp)
    target_link_libraries(${target}_link_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>")
    target_link_options(${target}_link_check PRIVATE -Wl,--no-undefined)
    add_dependencies(pbound_link_checks ${target}_link_check)
  endif()
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layer-links.txt CONTENT "${PBOUND_LAYER_LINKS}")
add_dependencies(pbound_tests pbound_link_checks)
