add_library(cfear_cli STATIC cli_args.cpp progress.cpp)
target_link_libraries(cfear_cli PUBLIC cfear)
target_include_directories(cfear_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(cfear_cli PRIVATE ${CFEAR_WARNINGS})

add_executable(cfear_convert cfear_convert.cpp)
target_link_libraries(cfear_convert PRIVATE cfear_cli)
target_compile_options(cfear_convert PRIVATE ${CFEAR_WARNINGS})
install(TARGETS cfear_convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
