# Build step (cmake -P): records HEAD's revision and its tree under the paths whose
# changes make a report's revision "-dirty", for the in-process dirty check of
# git_state.h. Run by the build whenever HEAD moves. Usage:
#   cmake -DROOT=<repository> -DOUT=<file> -P record_git_tree.cmake
execute_process(COMMAND git -C ${ROOT} rev-parse HEAD
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rev_failed ERROR_QUIET)
execute_process(COMMAND git -C ${ROOT} ls-tree -r HEAD -- pipeline models scenarios CMakeLists.txt
                OUTPUT_VARIABLE tree RESULT_VARIABLE tree_failed ERROR_QUIET)
if(rev_failed OR tree_failed)
  file(WRITE ${OUT} "")  # not a checkout: the binary falls back to asking git
else()
  file(WRITE ${OUT} "${revision}\n${tree}")
endif()
