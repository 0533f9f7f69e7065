add_library(adam_script STATIC
  detail/lexer.cpp
  detail/utf8.cpp
  ast.cpp
  parser.cpp
  build.cpp
  printer.cpp
  script.cpp)
target_link_libraries(adam_script PUBLIC adam_robot)
