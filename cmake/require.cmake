# ndacatch_require(<found-var> <debian-package> <what>)
#
# Stops the configure step with a message that names the Debian package to
# install when <found-var> is false or *-NOTFOUND: a new machine's first
# question is "which package?", not "which CMake variable?".
function(ndacatch_require found_var debian_package what)
  if(NOT ${found_var})
    message(FATAL_ERROR
      "ndacatch: ${what} not found. Install the Debian package ${debian_package} "
      "(as root: apt-get update && apt-get install ${debian_package}), or run "
      "bash scripts/setup.sh, which installs every package the build needs.")
  endif()
endfunction()
