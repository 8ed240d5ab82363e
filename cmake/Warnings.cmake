# Warnings for project code: errors when ROTORSIM_WERROR is on; third-party headers are SYSTEM.
function(rotorsim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    $<$<BOOL:${ROTORSIM_WERROR}>:-Werror>)
endfunction()
