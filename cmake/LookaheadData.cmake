# The runtime data the programs read (support/data_directory.hpp): installed to
# <prefix>/share/lookahead/<folder>, and linked into the build tree as
# build/share/lookahead/<folder> -> <source>/<folder>, so that build/bin/<program> finds it
# the same way an installed program does (<program dir>/../share/lookahead) and a folder
# missing from this list fails in the build tree too, not only once installed.
set(LOOKAHEAD_DATA_FOLDERS
  executor/bindings      # domain bindings (the fruit task's, and others)
  pddl/fruit-stacking    # the domains the bindings name, and the project's small domains
  pddl/basket-packing
  pddl/fruits
  pddl/boxes-doors
  pddl/unsolvable
  robot/urdf             # arms
  robot/config           # the thesis arm's servo chain, the Kinect cameras
)
set(LOOKAHEAD_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/lookahead)
set(build_data_dir ${PROJECT_BINARY_DIR}/share/lookahead)
foreach(folder ${LOOKAHEAD_DATA_FOLDERS})
  get_filename_component(parent ${folder} DIRECTORY)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${LOOKAHEAD_INSTALL_DATADIR}/${folder}
    PATTERN "*.py" EXCLUDE)
  file(MAKE_DIRECTORY ${build_data_dir}/${parent})
  if(IS_SYMLINK ${build_data_dir}/${folder})
    file(REMOVE ${build_data_dir}/${folder})
  endif()
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${build_data_dir}/${folder} SYMBOLIC)
endforeach()
