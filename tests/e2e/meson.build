# end-to-end
