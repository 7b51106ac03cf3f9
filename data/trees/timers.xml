<?xml version="1.0"?>
<!-- Reactive control with the injected clock (bt run advances it 10 ms per tick):
     the Timeout (120 ms) halts the slow Sleep at t = 120 ms; the Fallback then takes the
     Delay branch (50 ms, until t = 170 ms). The FAILURE is caught, so the tree succeeds after
     18 ticks (t = 0, 10, ..., 170 ms) with timed_out = 1 and done = 1. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="timed_out := 0; done := 0"/>
      <Fallback>
        <Timeout msec="120">
          <Sleep msec="1000" _onHalted="timed_out := 1"/>
        </Timeout>
        <Delay delay_msec="50">
          <Script code="done := 1"/>
        </Delay>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
