// rovernav-replay: see `rovernav-replay --help`.
#include <iostream>

#include "replay/replay.hpp"

int main(int argc, char** argv) {
  return rovernav::replay::run(argc, argv, std::cout, std::cerr);
}
