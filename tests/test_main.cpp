// GoogleTest main shared by pdw's test programs. A listener fails any test during which ODE raised a
// message (a warning from the engine is a bug in how pdw drives it), as MuJoCo's fixture does.

#include <gtest/gtest.h>

#include "sim/ode_support.hpp"

namespace {
class FailOnEngineMessages : public testing::EmptyTestEventListener {
  long long before_ = 0;
  // Every thread counts: worker threads of an evaluation simulate too.
  void OnTestStart(const testing::TestInfo&) override { before_ = pdw::OdeMessageCountAllThreads(); }
  void OnTestEnd(const testing::TestInfo&) override {
    EXPECT_EQ(pdw::OdeMessageCountAllThreads(), before_) << "ODE raised messages during this test";
  }
};
}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  pdw::EnsureOdeForThisThread();
  testing::UnitTest::GetInstance()->listeners().Append(new FailOnEngineMessages);
  return RUN_ALL_TESTS();
}
