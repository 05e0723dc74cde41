# Cell lines whose names read like an absorbance ("A549" is no read at 549 nm): the letter A
# and three digits. Upper case, as the lines are written.
a_named: [A549, A431, A375, A498, A673, A172, A204, A253, A704, A427]
