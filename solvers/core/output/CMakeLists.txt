# Run folders: manifest, CSV series, HDF5/XDMF snapshots, provenance.
twinflume_module(tf_output DEPENDS tf_scene nlohmann_json::nlohmann_json
                 PRIVATE_LIBS hdf5::hdf5 OpenSSL::Crypto)

# The commit this build was made from (tf::build_commit), taken at every build, so that a run
# records the code of its binary, not the checkout's HEAD when it runs.
set(build_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
add_custom_target(tf_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${build_commit_cpp}
  COMMENT "Recording the source commit of this build")
target_sources(tf_output PRIVATE ${build_commit_cpp})
add_dependencies(tf_output tf_build_commit)
