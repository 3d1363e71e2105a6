# The layers' include roots and includes (see check_layers.py).
set(layer_args)
foreach(layer raster pipeline state api platform glu)
  list(APPEND layer_args
       --layer "${layer}=$<JOIN:$<TARGET_PROPERTY:softgl_${layer},INCLUDE_DIRECTORIES>,:>")
endforeach()
add_test(NAME layer_includes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
                 --src ${CMAKE_SOURCE_DIR}/src --cxx ${CMAKE_CXX_COMPILER}
                 "--flags=-I$<JOIN:$<TARGET_PROPERTY:glm::glm,INTERFACE_INCLUDE_DIRECTORIES>, -I>"
                 ${layer_args})
set_tests_properties(layer_includes PROPERTIES LABELS layers)
