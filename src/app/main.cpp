#include <iostream>

#include "app/commands.h"

int main(int argc, char** argv) { return adam::app::run_cli(argc, argv, std::cout, std::cerr); }
