add_subdirectory(common)
add_subdirectory(report)
add_subdirectory(studies)
add_subdirectory(cli)
