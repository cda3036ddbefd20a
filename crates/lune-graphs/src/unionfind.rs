//! Union–find with path halving and union by rank (Tarjan 1975; Tarjan and
//! van Leeuwen, J. ACM 31(2):245–281, 1984).

/// Disjoint sets over `0..n`, `n < 2^31`, in ONE array: `parent[x]` is the
/// parent of `x`, or, for a root, `ROOT + rank` (the rank bounds the height
/// of the tree, below 32). A union touches each root once, not twice.
pub struct UnionFind {
    parent: Vec<u32>,
}

/// Entries at or above this mark a root.
const ROOT: u32 = 1 << 31;

impl UnionFind {
    /// `n` singleton sets `{0}, …, {n-1}`.
    pub fn new(n: usize) -> Self {
        debug_assert!(
            n < ROOT as usize,
            "union-find over fewer than 2^31 elements"
        );
        UnionFind {
            parent: vec![ROOT; n],
        }
    }

    /// The entry of `x` (a read with no effect: to bring it into the cache
    /// ahead of [`Self::union`]).
    #[inline]
    pub fn peek(&self, x: u32) -> u32 {
        self.parent[x as usize]
    }

    /// The root of `x`'s set (path halving on the way).
    #[inline]
    pub fn find(&mut self, mut x: u32) -> u32 {
        loop {
            let p = self.parent[x as usize];
            if p >= ROOT {
                return x;
            }
            let g = self.parent[p as usize];
            if g >= ROOT {
                return p;
            }
            self.parent[x as usize] = g;
            x = g;
        }
    }

    /// Join the sets of `a` and `b`; `false` if they were already one set.
    #[inline]
    pub fn union(&mut self, a: u32, b: u32) -> bool {
        let (mut ra, mut rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        let (ka, kb) = (self.parent[ra as usize], self.parent[rb as usize]);
        if ka < kb {
            core::mem::swap(&mut ra, &mut rb);
        }
        self.parent[rb as usize] = ra;
        if ka == kb {
            self.parent[ra as usize] += 1;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unions_and_finds_on_a_path_and_a_cycle() {
        let mut uf = UnionFind::new(6);
        assert!(uf.union(0, 1));
        assert!(uf.union(2, 3));
        assert!(uf.union(1, 2));
        assert!(!uf.union(3, 0), "0-1-2-3 already joined");
        assert_eq!(uf.find(0), uf.find(3));
        assert_ne!(uf.find(4), uf.find(0));
        assert!(uf.union(4, 5));
        assert!(uf.union(5, 0));
        assert_eq!(uf.find(4), uf.find(2));
    }
}
