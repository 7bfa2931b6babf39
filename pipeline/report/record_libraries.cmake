# Build step (cmake -P): records the installed version of each Debian package the
# reports name, one "<package>=<version>" line each, with one dpkg-query. Run by the
# build whenever the dpkg database changes. Usage:
#   cmake -DOUT=<file> "-DPACKAGES=a;b;c" -P record_libraries.cmake
execute_process(COMMAND dpkg-query -W "-f=\${Package}=\${Version}\\n" ${PACKAGES}
                OUTPUT_VARIABLE versions ERROR_QUIET)
file(WRITE ${OUT} "${versions}")
