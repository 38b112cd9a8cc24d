//! The direct-feedthrough graph of a co-simulation system: nodes are connected variables
//! (`component.variable`), edges run from an output to the inputs it is connected to and, inside
//! a component, from an input to the outputs that depend on it directly (ModelStructure). A
//! topological order of this graph is the order in which a master reads outputs and sets inputs
//! so that every input gets its source's value of this communication point; a cycle is an
//! algebraic loop.

/// A directed graph of named nodes.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    names: Vec<String>,
    edges: Vec<Vec<usize>>,
}

impl Graph {
    /// Add a node; returns its index.
    pub fn add_node(&mut self, name: impl Into<String>) -> usize {
        self.names.push(name.into());
        self.edges.push(Vec::new());
        self.names.len() - 1
    }

    /// Add the edge `from -> to` (`to` must be visited after `from`).
    pub fn add_edge(&mut self, from: usize, to: usize) {
        if !self.edges[from].contains(&to) {
            self.edges[from].push(to);
        }
    }

    /// The name of node `i`.
    pub fn name(&self, i: usize) -> &str {
        &self.names[i]
    }

    /// Every node once, each after all its predecessors; ties keep the order the nodes were
    /// added in (Kahn's algorithm with the smallest ready index first, so the order is
    /// deterministic). `Err` holds one cycle, as the nodes along it, first node repeated last.
    pub fn order(&self) -> Result<Vec<usize>, Vec<usize>> {
        let n = self.names.len();
        let mut indegree = vec![0usize; n];
        for targets in &self.edges {
            for &t in targets {
                indegree[t] += 1;
            }
        }
        let mut ready: std::collections::BTreeSet<usize> =
            (0..n).filter(|&i| indegree[i] == 0).collect();
        let mut out = Vec::with_capacity(n);
        while let Some(i) = ready.pop_first() {
            out.push(i);
            for &t in &self.edges[i] {
                indegree[t] -= 1;
                if indegree[t] == 0 {
                    ready.insert(t);
                }
            }
        }
        if out.len() == n {
            Ok(out)
        } else {
            Err(self.find_cycle(&indegree))
        }
    }

    /// A cycle among the nodes Kahn's algorithm could not order (indegree left > 0): each of
    /// them has a predecessor among them, so following predecessors must repeat a node.
    fn find_cycle(&self, indegree: &[usize]) -> Vec<usize> {
        let stuck = |i: usize| indegree[i] > 0;
        let Some(start) = (0..self.names.len()).find(|&i| stuck(i)) else {
            return Vec::new();
        };
        let preds =
            |i: usize| (0..self.names.len()).find(|&p| stuck(p) && self.edges[p].contains(&i));
        let mut path = vec![start];
        let mut cur = start;
        loop {
            let Some(p) = preds(cur) else {
                return path;
            };
            if let Some(pos) = path.iter().position(|&x| x == p) {
                let mut cycle: Vec<usize> = path[pos..].to_vec();
                cycle.reverse();
                cycle.push(cycle[0]);
                return cycle;
            }
            path.push(p);
            cur = p;
        }
    }

    /// A cycle as `a -> b -> ... -> a`.
    pub fn describe(&self, cycle: &[usize]) -> String {
        cycle
            .iter()
            .map(|&i| self.names[i].as_str())
            .collect::<Vec<_>>()
            .join(" -> ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chain(names: &[&str], edges: &[(usize, usize)]) -> Graph {
        let mut g = Graph::default();
        for n in names {
            g.add_node(*n);
        }
        for &(a, b) in edges {
            g.add_edge(a, b);
        }
        g
    }

    #[test]
    fn orders_a_chain_against_the_insertion_order() {
        // c -> b -> a, added as a, b, c.
        let g = chain(&["a", "b", "c"], &[(2, 1), (1, 0)]);
        assert_eq!(g.order(), Ok(vec![2, 1, 0]));
    }

    #[test]
    fn independent_nodes_keep_their_order() {
        let g = chain(&["a", "b", "c", "d"], &[(3, 0)]);
        assert_eq!(g.order(), Ok(vec![1, 2, 3, 0]));
    }

    #[test]
    fn finds_and_names_a_loop() {
        // x feeds a loop a -> b -> c -> a; d hangs off it.
        let g = chain(
            &["x", "a", "b", "c", "d"],
            &[(0, 1), (1, 2), (2, 3), (3, 1), (3, 4)],
        );
        let cycle = g.order().unwrap_err();
        assert_eq!(cycle.first(), cycle.last());
        assert_eq!(cycle.len(), 4, "{cycle:?}");
        let text = g.describe(&cycle);
        for n in ["a", "b", "c"] {
            assert!(text.contains(n), "{text}");
        }
        // Every step of the reported cycle is an edge.
        for w in cycle.windows(2) {
            assert!(g.edges[w[0]].contains(&w[1]), "{text}");
        }
    }

    #[test]
    fn a_self_loop_is_a_loop() {
        let g = chain(&["a"], &[(0, 0)]);
        assert_eq!(g.order().unwrap_err(), vec![0, 0]);
    }
}
