# Sources and installed headers name every Fracas header under one root: "fracas/X.hpp" for the core (src/fracas/)
# and "fracas/<pkg>/X.hpp" for a package (packages/<pkg>/). In the build tree the packages' side of that root is a
# directory of symbolic links, fracas/<pkg> -> packages/<pkg>, so the sources stay where they are.
# fracas_package_include_tree(DIR SOURCE_DIR): makes DIR/fracas/<pkg> for every package of SOURCE_DIR/packages.
function(fracas_package_include_tree dir source_dir)
  file(GLOB package_dirs LIST_DIRECTORIES true "${source_dir}/packages/*")
  file(MAKE_DIRECTORY "${dir}/fracas")
  foreach(package_dir IN LISTS package_dirs)
    if(IS_DIRECTORY "${package_dir}")
      get_filename_component(package "${package_dir}" NAME)
      file(REMOVE "${dir}/fracas/${package}")
      file(CREATE_LINK "${package_dir}" "${dir}/fracas/${package}" SYMBOLIC)
    endif()
  endforeach()
endfunction()
