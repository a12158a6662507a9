// GoogleTest main shared by pdw's test programs. A listener fails any test during which ODE raised a
// message (a warning from the engine is a bug in how pdw drives it), as MuJoCo's fixture does.

#include <gtest/gtest.h>

#include "sim/ode_support.hpp"

namespace {
class FailOnEngineMessages : public testing::EmptyTestEventListener {
  int before_ = 0;
  void OnTestStart(const testing::TestInfo&) override { before_ = pdw::OdeMessageCount(); }
  void OnTestEnd(const testing::TestInfo&) override {
    EXPECT_EQ(pdw::OdeMessageCount(), before_) << "ODE raised messages on the test thread";
  }
};
}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  pdw::EnsureOdeForThisThread();
  testing::UnitTest::GetInstance()->listeners().Append(new FailOnEngineMessages);
  return RUN_ALL_TESTS();
}
