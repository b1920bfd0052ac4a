// The task registry (scenarios/tasks/task_registry.h): every task a
// scenario file can name has exactly one runner, and an unknown name is an
// InputError that lists the known ones.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "core/input_error.h"
#include "scenarios/config/scenario.h"
#include "scenarios/tasks/task_registry.h"

namespace golfdrive::scenarios {
namespace {

TEST(TaskRegistry, EveryScenarioTaskHasOneRunnerAndNoOther) {
  std::set<std::string> registered;
  for (const auto& t : registeredTasks()) {
    EXPECT_TRUE(registered.insert(t.name).second) << t.name << " registered twice";
    EXPECT_TRUE(static_cast<bool>(t.run)) << t.name;
  }
  const auto& readable = scenarioTaskNames();
  EXPECT_EQ(registered, std::set<std::string>(readable.begin(), readable.end()));
  for (const auto& name : readable) EXPECT_EQ(findTask(name).name, name);
}

TEST(TaskRegistry, AnUnknownTaskNamesTheKnownOnes) {
  try {
    findTask("simulat");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'simulat'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("simulate, optimize"));
  }
}

}  // namespace
}  // namespace golfdrive::scenarios
