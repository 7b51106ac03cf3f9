<?xml version="1.0"?>
<!-- <include>: the Patrol tree comes from include_lib.xml (relative to this file).
     RUNNING after --max-ticks ticks: InfiniteLoop never completes; laps counts the ticks. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="include_lib.xml"/>
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="laps := 0"/>
      <InfiniteLoop>
        <SubTree ID="Patrol" _autoremap="true"/>
      </InfiniteLoop>
    </Sequence>
  </BehaviorTree>
</root>
