# The install rules and the package, end to end: a fresh prefix, the demo run from elsewhere.
add_test(NAME install_fresh_prefix_runs_the_demo
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_run.sh ${PROJECT_BINARY_DIR})
add_test(NAME package_deb_names_its_dependencies
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_deb.sh ${PROJECT_BINARY_DIR})
# Both read the whole build; cpack also installs into its own staging folder.
set_tests_properties(install_fresh_prefix_runs_the_demo package_deb_names_its_dependencies
  PROPERTIES RUN_SERIAL TRUE)
set_tests_properties(install_fresh_prefix_runs_the_demo PROPERTIES
  ENVIRONMENT "DOCKRING_GST_TOOL_ENV=${DOCKRING_GST_TOOL_ENV}")
