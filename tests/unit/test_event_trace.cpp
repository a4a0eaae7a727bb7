// The planners' one tracing mechanism (util/EventTrace.h): off, it records nothing; on, it appends
// each event in order, stamped with the time since the run started, and hands back the event
// appended so that its caller can fill in the rest.
#include "util/EventTrace.h"

#include <gtest/gtest.h>
#include <string>

using namespace graspbox;

namespace
{
struct Note
{
  double timeMs = -1.0;
  std::string text;
};
} // namespace

TEST(EventTrace, OffRecordsNothingOnAppendsInOrderWithTimes)
{
  const auto start = TraceClock::now();
  EventTrace<Note> off(nullptr, start);
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.add({ 0.0, "dropped" }), nullptr);

  std::vector<Note> notes;
  EventTrace<Note> on(&notes, start);
  ASSERT_TRUE(on.enabled());
  Note* first = on.add({ 123.0, "first" }); // the stamp replaces whatever time the event had
  ASSERT_NE(first, nullptr);
  first->text += " (filled in)";
  on.add({ 0.0, "second" });
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0].text, "first (filled in)");
  EXPECT_EQ(notes[1].text, "second");
  EXPECT_GE(notes[0].timeMs, 0.0);
  EXPECT_LE(notes[0].timeMs, notes[1].timeMs);
  // Measured from the start: at most the time elapsed by now (123 ms have not passed), not kept.
  const double now = msSince(start);
  EXPECT_LE(notes[1].timeMs, now);
  if (now < 123.0)
    EXPECT_NE(notes[0].timeMs, 123.0);
}
