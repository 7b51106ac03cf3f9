<?xml version="1.0"?>
<!-- Parallel with thresholds, Switch on a blackboard value, IfThenElse, RetryUntilSuccessful.
     SUCCESS after 4 ticks: mode = "fast", branch = "fast", attempts = 3, parallel_done = 1. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="mode := 'fast'; attempts := 0; parallel_done := 0"/>
      <Switch2 variable="{mode}" case_1="slow" case_2="fast">
        <Script code="branch := 'slow'"/>
        <Script code="branch := 'fast'"/>
        <Script code="branch := 'default'"/>
      </Switch2>
      <RetryUntilSuccessful num_attempts="5">
        <IfThenElse>
          <ScriptCondition code="attempts &gt;= 2"/>
          <AlwaysSuccess/>
          <ForceFailure><Script code="attempts += 1"/></ForceFailure>
        </IfThenElse>
      </RetryUntilSuccessful>
      <Script code="attempts += 1"/>
      <Parallel success_count="2" failure_count="2">
        <Sleep msec="20"/>
        <Sleep msec="30"/>
        <Sleep msec="500"/>
      </Parallel>
      <Script code="parallel_done := 1"/>
    </Sequence>
  </BehaviorTree>
</root>
