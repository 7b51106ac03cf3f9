<?xml version="1.0"?>
<!-- Pre/post conditions. battery drops by 10 per tick inside a ReactiveSequence; the charging
     Sleep runs while battery > 50 (_while) and is halted when it drops (_onHalted), _skipIf
     and _successIf decide without ticking, _onSuccess/_onFailure/_post count results.
     SUCCESS after 5 ticks: battery = 50, halted = 1, skipped = 1 (50 is not < 50), ok = 1,
     post = 1. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="battery := 100; halted := 0; skipped := 0; post := 0; ok := 0"/>
      <ReactiveSequence>
        <Script code="battery -= 10"/>
        <Sleep msec="10000" _while="battery &gt; 50" _onHalted="halted := 1"/>
      </ReactiveSequence>
      <Script code="skipped := 1" _skipIf="battery &lt; 50"/>
      <AlwaysFailure _successIf="halted == 1" _onSuccess="ok := 1" _onFailure="ok := -1" _post="post += 1"/>
    </Sequence>
  </BehaviorTree>
</root>
