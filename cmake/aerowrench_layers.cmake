# Per-layer include roots (docs/design.md "Layers"): a layer's target sees its own headers and,
# through what it links, those of the layers below it; never a layer above.
#
# Every source spells a header "control/xxx.hpp". Instead of src/ (which holds every layer) each
# layer gets its own root in the build tree, <build>/layer_include/<layer>/, holding one symbolic
# link <layer> -> src/<layer>. aerowrench_sim, say, is given only layer_include/sim, so
# "sim/world/world.hpp" resolves and "control/types.hpp" or "runtime/co_simulation.hpp" does
# not. The installed targets see include/aerowrench instead, where every layer's headers sit
# together.
# test/structure/ proves it by compiling probes with each layer's own flags.

# aerowrench_layer_include_root(<layer> <out-var>): makes the root and returns its path.
function(aerowrench_layer_include_root layer out_var)
  set(root ${PROJECT_BINARY_DIR}/layer_include/${layer})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${layer} ${root}/${layer} SYMBOLIC)
  set(${out_var} ${root} PARENT_SCOPE)
endfunction()

# aerowrench_layer_includes(<target> <layer> <PUBLIC|PRIVATE>): gives <target> the root of
# <layer> in the build tree, include/aerowrench once installed.
function(aerowrench_layer_includes target layer scope)
  aerowrench_layer_include_root(${layer} root)
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerowrench>)
endfunction()
