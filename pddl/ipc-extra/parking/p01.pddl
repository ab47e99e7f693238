; parking p01, written by pddl/ipc-extra/generate.py
(define (problem parking-p01)
  (:domain parking)
  (:objects
    car_00 car_01 car_02 car_03 - car
    curb_0 curb_1 curb_2 - curb
  )
  (:init
    (at-curb car_03)
    (at-curb-num car_03 curb_1)
    (at-curb car_00)
    (at-curb-num car_00 curb_0)
    (at-curb car_02)
    (at-curb-num car_02 curb_2)
    (behind-car car_01 car_03)
    (car-clear car_00)
    (car-clear car_01)
    (car-clear car_02)
    (= (total-cost) 0)
  )
  (:goal (and
    (at-curb-num car_01 curb_1)
    (at-curb-num car_02 curb_0)
    (at-curb-num car_00 curb_2)
    (behind-car car_03 car_00)
  ))
  (:metric minimize (total-cost))
)
