#include <gtest/gtest.h>

#include "topic_route.h"

using namespace rice_dashboard;

TEST(TopicRoute, FindsLineAndKindUnderThePrefix) {
  auto route = route_topic("rice", "rice/line-1/batch");
  ASSERT_TRUE(route);
  EXPECT_EQ(route->line, "line-1");
  EXPECT_EQ(route->kind, TopicKind::batch);
  route = route_topic("plant/rice", "plant/rice/<img src=x>&'\"/status");
  ASSERT_TRUE(route);
  EXPECT_EQ(route->line, "<img src=x>&'\"");
  EXPECT_EQ(route->kind, TopicKind::status);
  EXPECT_EQ(route_topic("rice", "rice/l/health")->kind, TopicKind::health);
  EXPECT_EQ(route_topic("rice", "rice/l/image")->kind, TopicKind::image);
}

TEST(TopicRoute, RefusesOtherTopics) {
  EXPECT_FALSE(route_topic("rice", "rice/line-1/kernels"));  // not one of the four
  EXPECT_FALSE(route_topic("rice", "rice//batch"));          // empty line name
  EXPECT_FALSE(route_topic("rice", "rice/a/b/batch"));       // a deeper topic
  EXPECT_FALSE(route_topic("rice", "rice/<b>x</b>/batch"));  // '/' cannot be in a name
  EXPECT_FALSE(route_topic("rice", "ricex/a/batch"));        // another prefix that starts alike
  EXPECT_FALSE(route_topic("rice", "rice/batch"));
  EXPECT_FALSE(route_topic("rice", "rice"));
  EXPECT_FALSE(route_topic("rice", "other/a/batch"));
}

TEST(TopicRoute, SubscribesToTheFourKinds) {
  EXPECT_EQ(subscription_filters("plant/rice"),
            (std::vector<std::string>{"plant/rice/+/batch", "plant/rice/+/status", "plant/rice/+/health",
                                      "plant/rice/+/image"}));
}

TEST(TopicRoute, RefusesPrefixesThatCannotBeSubscribed) {
  EXPECT_NO_THROW(check_topic_prefix("rice"));
  EXPECT_NO_THROW(check_topic_prefix("site-a/rice"));
  EXPECT_THROW(check_topic_prefix(""), std::invalid_argument);
  EXPECT_THROW(check_topic_prefix("rice/"), std::invalid_argument);
  EXPECT_THROW(check_topic_prefix("/rice"), std::invalid_argument);
  EXPECT_THROW(check_topic_prefix("rice/+"), std::invalid_argument);
  EXPECT_THROW(check_topic_prefix("#"), std::invalid_argument);
}
