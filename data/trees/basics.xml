<?xml version="1.0"?>
<!-- Controls, scripts and the blackboard. `marionette bt run basics.xml`:
     SUCCESS after 1 tick; count = 3, greeting = "hello world", answer = "42" (SetBlackboard
     writes text), ratio = 0.75 (arithmetic gives doubles), ok = 1.0 (true is the number 1). -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="main">
      <Script code="count := 0; greeting := 'hello' .. ' ' .. 'world'; ok := true"/>
      <Repeat num_cycles="3">
        <Script code="count += 1"/>
      </Repeat>
      <Fallback>
        <ScriptCondition code="count &gt; 5"/>
        <SetBlackboard value="42" output_key="answer"/>
      </Fallback>
      <Script code="ratio := count / 4"/>
      <Inverter>
        <ScriptCondition code="count != 3 || greeting != 'hello world'"/>
      </Inverter>
    </Sequence>
  </BehaviorTree>
</root>
