// rovernav-stack: see `rovernav-stack --help`.
#include <iostream>

#include "stack/stack.hpp"

int main(int argc, char** argv) {
  return rovernav::stack::run(argc, argv, std::cout, std::cerr);
}
