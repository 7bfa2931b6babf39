,nnameame: ble13
ki: t