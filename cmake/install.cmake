# `cmake --install build --prefix P` and `cpack -G DEB` (scripts/package.sh): the executable,
# the manual page, bash and zsh completions and the documentation.
include(GNUInstallDirs)

install(TARGETS rotkey RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${ROTKEY_SHARE}/rotkey.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${ROTKEY_SHARE}/rotkey.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME rotkey)
# zsh looks in PREFIX/share/zsh/site-functions; Debian's zsh, for packages in /usr, in
# /usr/share/zsh/vendor-completions. The prefix is known only when installing (cpack uses /usr).
install(CODE "
  if(CMAKE_INSTALL_PREFIX MATCHES \"/usr$\")
    set(rotkey_zsh_dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions\")
  else()
    set(rotkey_zsh_dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/zsh/site-functions\")
  endif()
  file(INSTALL DESTINATION \"\${rotkey_zsh_dir}\" TYPE FILE FILES \"${ROTKEY_SHARE}/_rotkey\")
")
# changelog.gz is Debian's changelog of the package (packaging/changelog); CHANGELOG.md says
# what changed.
# docs/ keeps its folder, so that the README's links hold.
install(FILES README.md CHANGELOG.md ${ROTKEY_SHARE}/changelog.gz packaging/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES docs/architecture.md docs/build-step.md docs/cli.md docs/conventions.md docs/format.md docs/keyframes.schema.json
              docs/numerics.md docs/performance.md docs/safety.md docs/benchmarks.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

set(CPACK_PACKAGE_NAME rotkey)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the rotkey authors")
set(CPACK_PACKAGE_CONTACT "rotkey maintainers <maintainers@rotkey.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "convert, resample and inspect glTF rotation keyframes")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # rotkey_<version>_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends from dpkg-shlibdeps: libtinygltf2d, libmeshoptimizer2d, ...
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The extended description; cpack puts the summary above it.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "rotkey reads orientation keyframes in any representation (matrices, Euler and
fixed angles in any axis order, heading-pitch-roll, axis-angle, rotation
vectors, quaternions) from keyframe JSON, glTF/GLB and BVH motion capture,
resamples them with slerp or quaternion splines within a tolerance, and writes
glTF 2.0 animation channels, optionally quantized and meshopt-compressed.")
include(CPack)
