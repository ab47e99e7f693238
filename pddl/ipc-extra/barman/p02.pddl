; barman p02, written by pddl/ipc-extra/generate.py
(define (problem barman-p02)
  (:domain barman)
  (:objects
    shaker1 - shaker
    left right - hand
    shot1 shot2 shot3 - shot
    ingredient1 ingredient2 ingredient3 - ingredient
    cocktail1 cocktail2 - cocktail
    dispenser1 dispenser2 dispenser3 - dispenser
    l0 l1 l2 - level
  )
  (:init
    (ontable shaker1)
    (clean shaker1)
    (empty shaker1)
    (handempty left)
    (handempty right)
    (shaker-empty-level shaker1 l0)
    (shaker-level shaker1 l0)
    (next l0 l1)
    (next l1 l2)
    (ontable shot1)
    (clean shot1)
    (empty shot1)
    (ontable shot2)
    (clean shot2)
    (empty shot2)
    (ontable shot3)
    (clean shot3)
    (empty shot3)
    (dispenses dispenser1 ingredient1)
    (dispenses dispenser2 ingredient2)
    (dispenses dispenser3 ingredient3)
    (cocktail-part1 cocktail1 ingredient1)
    (cocktail-part2 cocktail1 ingredient3)
    (cocktail-part1 cocktail2 ingredient1)
    (cocktail-part2 cocktail2 ingredient2)
    (= (total-cost) 0)
  )
  (:goal (and
    (contains shot1 cocktail1)
    (contains shot2 cocktail2)
  ))
  (:metric minimize (total-cost))
)
