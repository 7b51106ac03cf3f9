<?xml version="1.0"?>
<!-- SubTree scoping: explicit remapping, a literal, a default from the TreeNodesModel, and
     _autoremap. SUCCESS after 1 tick; target = 6, speed = 0.5 (from the default), shared = 2,
     and the SubTrees' own keys (local, step) are not in the root blackboard. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="target := 3; shared := 1"/>
      <SubTree ID="Double" name="double_target" value="{target}" factor="2"/>
      <SubTree ID="Shared" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Double">
    <Sequence>
      <Script code="value := value * factor; local := 1"/>
      <SetBlackboard value="{rate}" output_key="out_speed"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Shared">
    <Script code="shared += 1; _step := 1"/>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Double">
      <input_port name="value"/>
      <input_port name="factor" default="1"/>
      <input_port name="rate" default="0.5"/>
      <output_port name="out_speed" default="{speed}"/>
    </SubTree>
  </TreeNodesModel>
</root>
