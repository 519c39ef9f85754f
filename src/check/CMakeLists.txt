# Parameter checks shared by every layer: header-only, the standard library only, below control.
add_library(aerowrench_check INTERFACE)
add_library(aerowrench::check ALIAS aerowrench_check)
aerowrench_layer_includes(aerowrench_check check INTERFACE)  # cmake/aerowrench_layers.cmake
target_compile_features(aerowrench_check INTERFACE cxx_std_20)
