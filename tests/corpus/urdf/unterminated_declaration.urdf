<?xml___c="n
