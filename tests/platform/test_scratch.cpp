// The scratch owner: one holder at a time, and a second claim is fatal (not corrupt data).
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>

#include "platform/scratch.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using rovernav::platform::ScratchClaim;
using rovernav::platform::ScratchOwner;

namespace {
// Runs `body` in a child process; true when the child died of SIGABRT (platform::fatal on host).
template <class Body>
bool aborts(Body body) {
  const pid_t pid = fork();
  if (pid == 0) {
    body();
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT;
}
}  // namespace

TEST_GROUP(Scratch){};

TEST(Scratch, AClaimHoldsTheRegionForItsScopeOnly) {
  // GIVEN a free region  WHEN one stage claims it for a scope
  ScratchOwner owner;
  POINTERS_EQUAL(nullptr, owner.holder());
  {
    const ScratchClaim claim(&owner, "range map");
    // THEN that stage holds it, and only inside the scope
    STRCMP_EQUAL("range map", owner.holder());
  }
  POINTERS_EQUAL(nullptr, owner.holder());
  // AND the next stage can claim it after
  {
    const ScratchClaim claim(&owner, "registration");
    STRCMP_EQUAL("registration", owner.holder());
  }
  LONGS_EQUAL(2, owner.claims());
}

TEST(Scratch, ASecondClaimWhileHeldIsFatal) {
  // GIVEN a region one stage holds  WHEN another claims it  THEN the software halts
  CHECK_TRUE(aborts([] {
    ScratchOwner owner;
    const ScratchClaim first(&owner, "range map");
    const ScratchClaim second(&owner, "registration");
  }));
  // AND so does a release by a stage that does not hold it
  CHECK_TRUE(aborts([] {
    ScratchOwner owner;
    owner.claim("range map");
    owner.release("registration");
  }));
  // AND a claim and release in turn is not
  CHECK_FALSE(aborts([] {
    ScratchOwner owner;
    owner.claim("range map");
    owner.release("range map");
  }));
}
