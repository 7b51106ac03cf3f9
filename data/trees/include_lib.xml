<?xml version="1.0"?>
<root BTCPP_format="4">
  <BehaviorTree ID="Patrol">
    <Sequence>
      <Script code="laps += 1"/>
      <AlwaysFailure/>
    </Sequence>
  </BehaviorTree>
</root>
