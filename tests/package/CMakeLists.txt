# The installed package from outside the tree: `cmake --install` into a fresh prefix, then a tiny
# project that knows nothing of hexbench's sources configures, builds and runs against it
# (consumer_test.cmake).
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_test
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DHEXAPOD=${PROJECT_SOURCE_DIR}/scenarios/hexapod.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 600)
