# cglm, header-only (its inline functions; libcglm itself is not linked). Sets CGLM_INCLUDE_DIR.
#
# A native build finds the headers where the system has them (Debian: libcglm-dev). A cross
# build (MinGW, or zig against an older glibc) must not put the build machine's /usr/include on
# its include path, where the other headers would shadow the target's: unless the target's own
# root has cglm, only the build machine's cglm/ folder is copied into the build tree
# (<build>/cglm-include/cglm) and that folder is used. RC_CGLM_HOST_DIR names where to copy it
# from (default: found in /usr/include or /usr/local/include).
if(CMAKE_CROSSCOMPILING)
  set(_rc_cglm_stage ${PROJECT_BINARY_DIR}/cglm-include)
  find_path(CGLM_INCLUDE_DIR cglm/cglm.h)
  if(NOT CGLM_INCLUDE_DIR OR CGLM_INCLUDE_DIR STREQUAL _rc_cglm_stage)
    find_path(RC_CGLM_HOST_DIR cglm/cglm.h PATHS /usr/include /usr/local/include
      NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH
      DOC "the build machine's folder holding cglm/ (copied for a cross build)")
    if(NOT RC_CGLM_HOST_DIR)
      message(FATAL_ERROR "cglm headers not found: install libcglm-dev or set RC_CGLM_HOST_DIR")
    endif()
    # (file(COPY) keeps the files' times and skips unchanged ones: nothing recompiles)
    file(COPY ${RC_CGLM_HOST_DIR}/cglm DESTINATION ${_rc_cglm_stage})
    set(CGLM_INCLUDE_DIR ${_rc_cglm_stage} CACHE PATH "cglm headers (a copy of cglm/ only)" FORCE)
  endif()
else()
  find_path(CGLM_INCLUDE_DIR cglm/cglm.h REQUIRED)
endif()
