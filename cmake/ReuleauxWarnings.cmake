# SPDX-License-Identifier: BSD-3-Clause
# Per-target warning and sanitizer settings (never global flags).

function(reuleaux_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast)
  if(REULEAUX_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(reuleaux_target_sanitizers target)
  if(REULEAUX_SANITIZERS)
    list(JOIN REULEAUX_SANITIZERS "," _san)
    target_compile_options(${target} PRIVATE -fsanitize=${_san} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${_san})
  endif()
endfunction()
